#pragma once
// The case-file tables of the stability analyses: [stability] and [[stage]] (docs/case-file.md).
// Called by parse_case() once the rotor, its bearing sets and [operating] are read; throws
// InputError at file:line:column.
#include <toml++/toml.h>

#include <string>

#include "rotor/io/case_file.hpp"

namespace rotor {

// Limits on what the tables may ask for.
inline constexpr std::int64_t kMaxStabilityModes = 100;
inline constexpr std::size_t kMaxStabilitySpeeds = 100;
inline constexpr std::int64_t kMaxLevel1Points = 201;
inline constexpr std::size_t kMaxStages = 100;
inline constexpr std::size_t kMaxStabilityDofs = 800;  // as [campbell]

// Fills c.stability from [stability] (speeds [rpm], modes, level1_node, level1_points) and the
// [[stage]] tables (node, power in kW for SI cases or hp for US cases, impeller_diameter and
// restrictive_dimension in the case's length unit, density_ratio or discharge_density and
// suction_density, type = "centrifugal" | "axial"). Speeds default to [operating] to (MCS), which
// [[stage]] requires (the Level I screening runs at MCS); every speed must be > 0 with omega_c
// damping and inside every tabulated bearing's table (of every bearing set) unless it
// extrapolates. A one-mass case takes neither table.
void read_stability_tables(const toml::table& root, const std::string& file, Case& c);

}  // namespace rotor
