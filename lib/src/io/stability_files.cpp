#include "rotor/io/stability_files.hpp"

#include <fmt/format.h>

#include "chunked_text.hpp"
#include "rotor/conventions.hpp"
#include "stability_summary.hpp"

namespace rotor {
namespace {

std::string number(double value) { return fmt::format("{}", value == 0.0 ? 0.0 : value); }

// The eight mode columns after analysis,speed_rpm,applied_cross_coupling.
std::string mode_columns(std::size_t index, const DampedMode& mode) {
  return fmt::format(
      "{},{},{},{},{},{},{}", index + 1, number(rad_per_s_to_rpm(mode.whirl_frequency)),
      number(rad_per_s_to_rpm(mode.natural_frequency)), number(mode.damping_ratio),
      number(mode.log_decrement), to_string(mode.whirl), mode.unstable() ? "unstable" : "ok");
}

void print_level1_point(ChunkedText& csv, double speed_rpm, double to_case, const Level1Point& p) {
  const std::string head =
      fmt::format("level1,{},{}", number(speed_rpm), number(p.applied_cross_coupling * to_case));
  if (p.status != EigenStatus::kOk)
    csv.print("{},,,,,,,{}\n", head, to_string(p.status));
  else if (!p.found)
    csv.print("{},,,,,,,no_forward_mode\n", head);
  else
    csv.print("{},{}\n", head, mode_columns(p.mode_index, p.mode));
}

}  // namespace

bool has_stability(const CaseResults& results) { return results.stability.has_value(); }

void write_stability_csv(const Case& c, const CaseResults& results, const TextSink& sink) {
  ChunkedText csv(sink);
  csv.print(
      "analysis,speed_rpm,applied_cross_coupling,mode,whirl_frequency_rpm,natural_frequency_rpm,"
      "damping_ratio,log_decrement,whirl,status\n");
  const StabilityResults& s = *results.stability;
  for (std::size_t k = 0; k < s.damped.size(); ++k) {
    const std::string speed = number(c.stability->speeds_rpm[k]);
    const DampedModes& p = s.damped[k];
    if (p.status != EigenStatus::kOk) {
      csv.print("damped,{},0,,,,,,,{}\n", speed, to_string(p.status));
      continue;
    }
    for (std::size_t m = 0; m < p.modes.size(); ++m)
      csv.print("damped,{},0,{}\n", speed, mode_columns(m, p.modes[m]));
  }
  if (s.level1) {
    const Level1Result& l = *s.level1;
    const double speed = rad_per_s_to_rpm(l.spin_speed);
    const double to_case = 1.0 / c.units.stiffness();
    for (const Level1Point& p : l.curve) print_level1_point(csv, speed, to_case, p);
    print_level1_point(csv, speed, to_case, l.at_anticipated);
    if (l.threshold) print_level1_point(csv, speed, to_case, l.at_threshold);
  }
  csv.finish();
}

std::string stability_csv(const Case& c, const CaseResults& results) {
  std::string csv;
  write_stability_csv(c, results, [&csv](std::string_view piece) { csv += piece; });
  return csv;
}

void write_damped_modes_csv(const Case& c, const CaseResults& results, const TextSink& sink) {
  ChunkedText csv(sink);
  csv.print("speed_rpm,mode,node,x_re,x_im,y_re,y_im\n");
  const StabilityResults& s = *results.stability;
  for (std::size_t k = 0; k < s.damped.size(); ++k) {
    const std::string speed = number(c.stability->speeds_rpm[k]);
    const DampedModes& p = s.damped[k];
    if (p.status != EigenStatus::kOk) continue;
    for (std::size_t m = 0; m < p.modes.size(); ++m) {
      const DampedMode& mode = p.modes[m];
      for (std::size_t n = 0; n < s.mesh_node_of_user.size(); ++n) {
        const std::size_t mesh_node = s.mesh_node_of_user[n];
        const std::complex<double> x = mode.shape[dof_index(mesh_node, Dof::kU)];
        const std::complex<double> y = mode.shape[dof_index(mesh_node, Dof::kV)];
        csv.print("{},{},{},{},{},{},{}\n", speed, m + 1, n + 1, number(x.real()), number(x.imag()),
                  number(y.real()), number(y.imag()));
      }
    }
  }
  csv.finish();
}

std::string damped_modes_csv(const Case& c, const CaseResults& results) {
  std::string csv;
  write_damped_modes_csv(c, results, [&csv](std::string_view piece) { csv += piece; });
  return csv;
}

nlohmann::ordered_json stability_summary(const Case& c, const StabilityResults& s) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["speeds_rpm"] = c.stability->speeds_rpm;
  j["modes"] = c.stability->modes;
  ordered_json points = ordered_json::array();
  bool unstable = false;
  for (std::size_t k = 0; k < s.damped.size(); ++k) {
    const DampedModes& p = s.damped[k];
    ordered_json point;
    point["speed_rpm"] = c.stability->speeds_rpm[k];
    point["status"] = std::string(to_string(p.status));
    ordered_json modes = ordered_json::array();
    for (std::size_t m = 0; m < p.modes.size(); ++m) {
      const DampedMode& mode = p.modes[m];
      unstable = unstable || mode.unstable();
      modes.push_back({{"mode", m + 1},
                       {"whirl_frequency_rpm", rad_per_s_to_rpm(mode.whirl_frequency)},
                       {"natural_frequency_rpm", rad_per_s_to_rpm(mode.natural_frequency)},
                       {"damping_ratio", mode.damping_ratio},
                       {"log_decrement", mode.log_decrement},
                       {"whirl", to_string(mode.whirl)},
                       {"unstable", mode.unstable()}});
    }
    point["modes"] = modes;
    points.push_back(point);
  }
  j["points"] = points;
  j["unstable"] = unstable;
  if (s.level1) {
    const Level1Result& l = *s.level1;
    const double to_case = 1.0 / c.units.stiffness();
    ordered_json level1;
    level1["standard"] =
        "API 617 7th ed. (2002) 2.6.5.5-2.6.5.8 Level I screening (criteria and formula as "
        "publicly described; see docs/case-file.md)";
    level1["speed_rpm"] = rad_per_s_to_rpm(l.spin_speed);
    level1["stiffness_unit"] = unit_name(Quantity::kStiffness, c.units.system);
    ordered_json stages = ordered_json::array();
    for (std::size_t i = 0; i < l.stage_cross_coupling.size(); ++i)
      stages.push_back({{"stage", i + 1},
                        {"node", c.stability->level1->stages[i].node + 1},
                        {"anticipated_cross_coupling", l.stage_cross_coupling[i] * to_case}});
    level1["stages"] = stages;
    level1["anticipated_cross_coupling"] = l.anticipated_cross_coupling * to_case;
    ordered_json placement = ordered_json::array();
    for (const AppliedCrossCoupling& q : l.placement)
      placement.push_back({{"node", q.node + 1}, {"share", q.stiffness}});
    level1["placement"] = placement;
    const bool evaluated = l.verdict != Level1Verdict::kNotEvaluated;
    if (l.threshold) {
      level1["threshold_cross_coupling"] = *l.threshold * to_case;
      level1["threshold_ratio"] = *l.threshold / l.anticipated_cross_coupling;
      level1["log_decrement_at_threshold"] = l.at_threshold.mode.log_decrement;
    } else {
      level1["threshold_cross_coupling"] = nullptr;
      level1["threshold_ratio"] = nullptr;
      level1["log_decrement_at_threshold"] = nullptr;
    }
    if (evaluated) {
      level1["log_decrement_at_anticipated"] = l.at_anticipated.mode.log_decrement;
      level1["whirl_frequency_rpm_at_anticipated"] =
          rad_per_s_to_rpm(l.at_anticipated.mode.whirl_frequency);
    } else {
      level1["log_decrement_at_anticipated"] = nullptr;
      level1["whirl_frequency_rpm_at_anticipated"] = nullptr;
    }
    level1["verdict"] = std::string(to_string(l.verdict));
    level1["reason"] = l.reason;
    j["level1"] = level1;
  }
  return j;
}

}  // namespace rotor
