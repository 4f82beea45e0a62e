#pragma once
#include <optional>
#include <string_view>

#include "rotor/numerics/fe_options.hpp"

namespace rotor {

// Which model of the rotor an unbalance response is computed with ([analysis] model).
enum class Formulation {
  kExact,          // exact dynamic stiffness of distributed-mass beam sections (the thesis)
  kFiniteElement,  // consistent-mass finite elements (Ruhl's FINITE5), fe_assembly.hpp
  kOneMass,        // the one-mass model of thesis appendix C, one_mass_model.hpp
};

std::string_view to_string(Formulation formulation);  // "exact", "fe", "one-mass"
std::optional<Formulation> formulation_from_string(std::string_view text);

// The [analysis] choices of a case. `fe` also sets the mesh of every eigenanalysis (Campbell
// diagrams), whatever the response formulation.
struct AnalysisOptions {
  Formulation model = Formulation::kExact;
  FeOptions fe;
};

}  // namespace rotor
