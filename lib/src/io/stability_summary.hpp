#pragma once
// The "stability" object of summary.json (result_files.cpp), kept beside stability.csv's writer.
// Private to rotor_io: it exposes nlohmann::json.
#include <nlohmann/json.hpp>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"

namespace rotor {

// {speeds_rpm, modes, points [{speed_rpm, status, modes [{mode, whirl_frequency_rpm,
//  natural_frequency_rpm, damping_ratio, log_decrement, whirl, unstable}]}], unstable,
//  level1 {standard, speed_rpm, stiffness_unit, stages [{stage, node, anticipated_cross_coupling}],
//  anticipated_cross_coupling, placement [{node, share}], threshold_cross_coupling (null: none up
//  to 10 Q_A), threshold_ratio, log_decrement_at_anticipated, whirl_frequency_rpm_at_anticipated,
//  log_decrement_at_threshold, verdict, reason}}
nlohmann::ordered_json stability_summary(const Case& c, const StabilityResults& results);

}  // namespace rotor
