#pragma once
// The critical speed parts of summary.json (result_files.cpp), kept beside the writers of
// critical_speed_map.csv and shapes.csv. Private to rotor_io: it exposes nlohmann::json.
#include <nlohmann/json.hpp>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"

namespace rotor {

// Adds, when the case asked for them:
//   "critical_speeds_rpm": [ascending],
//   "critical_speeds": {max_rpm, count, bearing_stiffness, search_limit_rpm, count_below_limit,
//                       zero_speed_modes, status, text, modes [{mode, speed_rpm, label, shape,
//                       and with bearing_stiffness "anisotropic" whirl, whirl_ratio,
//                       whirl_plane}]},
//   "critical_speed_map": {file, stiffness_unit, points, modes, rigid_bearing_rpm, free_free_rpm},
//   "shapes": [{id, kind, speed_rpm, status, note?}].
void add_critical_speed_summary(const Case& c,
                                const CaseResults& results,
                                nlohmann::ordered_json& summary);

}  // namespace rotor
