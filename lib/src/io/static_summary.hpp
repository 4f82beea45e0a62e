#pragma once
// The static part of summary.json (result_files.cpp), beside the writer of static.csv. Private to
// rotor_io: it exposes nlohmann::json.
#include <nlohmann/json.hpp>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"

namespace rotor {

// Adds, when the case has [static]:
//   "static": {file, supports, gravity [x, y] (length unit/s^2), status, weight [x, y],
//              bearing_loads [{name, node, load [x, y], magnitude}] (force unit; the load of the
//              journal on the bearing), max_deflection (length unit)}.
void add_static_summary(const Case& c, const CaseResults& results, nlohmann::ordered_json& summary);

}  // namespace rotor
