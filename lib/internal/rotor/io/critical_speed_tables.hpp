#pragma once
// The case-file tables of the critical speed analyses: [critical_speeds], [critical_speed_map] and
// [[shape]] (docs/case-file.md). Called by parse_case() once the rotor is read; each throws
// InputError at file:line:column.
#include <toml++/toml.h>

#include <string>

#include "rotor/io/case_file.hpp"

namespace rotor {

// Limits on what the tables may ask for.
inline constexpr int kMaxCriticalSpeedCount = 1000;
inline constexpr int kMaxMapModes = 50;
inline constexpr int kMaxMapPoints = 10'000;
inline constexpr std::size_t kMaxShapes = 1000;
// A map's cost grows as points x modes x sections (each critical speed is a Wittrick-Williams
// bisection over every section; below about 50 sections a fixed cost per speed dominates): about
// 17 us per unit of points x modes x max(sections, 50) on the 2-core reference machine, so this
// budget is about ten minutes. It admits every map of a rotor of up to 50 sections.
inline constexpr std::size_t kMaxMapWork = 30'000'000;

// Fills c.critical_speeds, c.critical_speed_map and c.shape_rpm from the three tables, checked
// against c.rotor: bearing_stiffness defaults to "anisotropic" when a bearing is anisotropic
// (kxx != kyy in a row), else to "mean" (the isotropic analysis), and
// shape speeds must lie inside every tabulated bearing's table unless it extrapolates.
void read_critical_speed_tables(const toml::table& root, const std::string& file, Case& c);

}  // namespace rotor
