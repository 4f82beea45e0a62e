#pragma once
// The case-file tables of the second formulations: [analysis], [one_mass] and [campbell]
// (docs/case-file.md). Called by parse_case(); each throws InputError at file:line:column.
#include <toml++/toml.h>

#include <optional>
#include <string>

#include "rotor/analysis/formulation.hpp"
#include "rotor/analysis/one_mass_model.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/units.hpp"

namespace rotor {

// [analysis]: model = "exact" | "fe" | "one-mass", elements_per_section, beam. Defaults when the
// table is absent: the exact model.
AnalysisOptions read_analysis_table(const toml::table& root, const std::string& file);

// [one_mass] (required with model = "one-mass", rejected otherwise): weight or mass, eccentricity
// or unbalance, ks, k, and c or omega_c, in the case's units. A one-mass case describes no shaft:
// [[material]], [[section]], [[disk]], [[bearing]], [[unbalance]], [campbell], [critical_speeds],
// [critical_speed_map] and [[shape]] are rejected.
std::optional<OneMassModel> read_one_mass_table(const toml::table& root,
                                                const std::string& file,
                                                const AnalysisOptions& analysis,
                                                const UnitFactors& units);

// Rejects an [analysis] elements_per_section whose mesh would exceed kMaxElements in total.
void check_fe_mesh(const toml::table& root, const std::string& file, const Case& c);

// [campbell]: speeds = { from, to, points } (rpm, linear) and modes; fills c.campbell_rpm and
// c.campbell_modes. Checks the request against the rotor read so far (c.rotor): no speed 0 with
// omega_c damping (C = omega_c / speed), speeds inside tabulated bearings unless extrapolated,
// and the finite element mesh within kMaxElements.
void read_campbell_table(const toml::table& root, const std::string& file, Case& c);

}  // namespace rotor
