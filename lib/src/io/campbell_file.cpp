#include "rotor/io/campbell_file.hpp"

#include <fmt/format.h>

#include "campbell_summary.hpp"
#include "chunked_text.hpp"
#include "rotor/conventions.hpp"

namespace rotor {
namespace {

std::string number(double value) { return fmt::format("{}", value); }

}  // namespace

void write_campbell_csv(const Case& c, const CaseResults& results, const TextSink& sink) {
  ChunkedText csv(sink);
  csv.print("spin_rpm,mode,whirl_frequency_rpm,damping_ratio,log_decrement,whirl,status\n");
  const CampbellDiagram& d = results.campbell;
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    const std::string speed = number(c.campbell_rpm[k]);
    const DampedModes& p = d.points[k];
    if (p.status != EigenStatus::kOk) {
      csv.print("{},,,,,,{}\n", speed, to_string(p.status));
      continue;
    }
    for (std::size_t m = 0; m < p.modes.size(); ++m) {
      const DampedMode& mode = p.modes[m];
      csv.print("{},{},{},{},{},{},{}\n", speed, m + 1,
                number(rad_per_s_to_rpm(mode.whirl_frequency)), number(mode.damping_ratio),
                number(mode.log_decrement), whirl_sign(mode.whirl),
                mode.unstable() ? "unstable" : "ok");
    }
  }
  csv.finish();
}

std::string campbell_csv(const Case& c, const CaseResults& results) {
  std::string csv;
  write_campbell_csv(c, results, [&csv](std::string_view piece) { csv += piece; });
  return csv;
}

nlohmann::ordered_json campbell_summary(const Case& c, const CampbellDiagram& d) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["speeds"] = {{"from_rpm", c.campbell_rpm.front()},
                 {"to_rpm", c.campbell_rpm.back()},
                 {"points", c.campbell_rpm.size()}};
  j["modes"] = c.campbell_modes;
  j["mesh"] = {{"elements_per_section", c.analysis.fe.elements_per_section == 0
                                            ? ordered_json("section elements")
                                            : ordered_json(c.analysis.fe.elements_per_section)},
               {"beam", to_string(c.analysis.fe.beam)}};
  ordered_json crossings = ordered_json::array();
  for (const CampbellDiagram::Crossing& x : d.crossings)
    crossings.push_back({{"mode", x.mode + 1},
                         {"speed_rpm", rad_per_s_to_rpm(x.spin_speed)},
                         {"whirl", to_string(x.whirl)},
                         {"log_decrement", x.log_decrement}});
  j["synchronous_crossings"] = crossings;
  j["unstable"] = !d.instabilities.empty() || d.unstable_point_count() > 0;
  if (!d.warning.empty()) j["warning"] = d.warning;
  ordered_json instabilities = ordered_json::array();
  for (const CampbellDiagram::InstabilityOnset& u : d.instabilities)
    instabilities.push_back({{"mode", u.mode + 1},
                             {"onset_rpm", rad_per_s_to_rpm(u.spin_speed)},
                             {"whirl_frequency_rpm", rad_per_s_to_rpm(u.whirl_frequency)},
                             {"whirl", to_string(u.whirl)},
                             {"refined", u.refined}});
  j["instabilities"] = instabilities;
  ordered_json failed = ordered_json::array();
  for (std::size_t k = 0; k < d.points.size(); ++k)
    if (d.points[k].status != EigenStatus::kOk) failed.push_back(c.campbell_rpm[k]);
  j["failed_speeds_rpm"] = failed;
  return j;
}

}  // namespace rotor
