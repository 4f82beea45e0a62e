#pragma once
// The "campbell" object of summary.json (result_files.cpp), kept beside campbell.csv's writer.
// Private to rotor_io: it exposes nlohmann::json.
#include <nlohmann/json.hpp>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"

namespace rotor {

// {speeds {from_rpm, to_rpm, points}, modes, mesh {elements_per_section, beam},
//  synchronous_crossings [{mode, speed_rpm, whirl, log_decrement}], unstable (bool),
//  instabilities [{mode, onset_rpm, whirl_frequency_rpm, whirl, refined}], failed_speeds_rpm}
nlohmann::ordered_json campbell_summary(const Case& c, const CampbellDiagram& diagram);

}  // namespace rotor
