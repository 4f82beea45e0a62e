#pragma once
// The finite element mesh and beam theory ([analysis] elements_per_section, beam,
// shaft_gyroscopic): plain data, without the assembly (fe_assembly.hpp).
#include "rotor/numerics/fe_beam_element.hpp"

namespace rotor {

// How a rotor is discretized by finite elements.
struct FeOptions {
  // Equal elements per shaft section; 0 = each section's own `elements` (Section::elements).
  int elements_per_section = 0;
  BeamTheory beam = BeamTheory::kEulerBernoulli;
  // The shaft's gyroscopic couple (kRayleigh, kTimoshenko); false drops it ([analysis]
  // shaft_gyroscopic), for comparison with non-rotating results. Disks keep theirs.
  bool shaft_gyroscopic = true;
};

}  // namespace rotor
