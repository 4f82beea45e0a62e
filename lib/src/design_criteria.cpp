#include "rotor/design_criteria.hpp"

#include <fmt/format.h>

#include "rotor/conventions.hpp"

namespace rotor {
namespace {

void append_failures(const Case& c,
                     const CaseResults& r,
                     const std::string& prefix,
                     std::vector<CriterionFailure>& out) {
  const double to_length = 1.0 / c.units.length;
  const std::string length = std::string(c.units.length_name());
  for (std::size_t i = 0; i < r.peak_margins.size() && i < r.peaks.size(); ++i) {
    const SeparationMargin& sm = r.peak_margins[i];
    if (!sm.amplification_known || sm.passes) continue;
    const ResponsePeak& p = r.peaks[i];
    out.push_back(
        {"separation margin",
         fmt::format("{}peak at node {}, {:.0f} rpm: separation margin {:.1f} %{}, "
                     "API 684 requires {:.1f} %",
                     prefix, p.node + 1, rad_per_s_to_rpm(p.spin_speed), sm.margin_percent,
                     sm.position == SeparationMargin::Position::kInside
                         ? " (inside the operating range)"
                         : "",
                     sm.required_percent)});
  }
  const auto case_name = [](const std::string& name) {
    return name.empty() ? std::string() : fmt::format(" (unbalance case '{}')", name);
  };
  for (const ProbeCheck& k : r.checks.probes)
    if (k.status == CheckStatus::kFail)
      out.push_back(
          {"amplitude limit",
           fmt::format("{}probe '{}'{}: {:.4g} {} peak to peak at {:.0f} rpm exceeds "
                       "A_vl = {:.4g} {}",
                       prefix, k.probe, case_name(k.unbalance_case), k.largest * to_length, length,
                       k.at_speed_rpm, k.limit * to_length, length)});
  for (const ClearanceCheck& k : r.checks.clearances) {
    if (k.status == CheckStatus::kFail)
      out.push_back(
          {"clearance",
           fmt::format("{}clearance '{}'{}: {:.4g} {} at {:.0f} rpm exceeds 75 % of the "
                       "radial clearance, {:.4g} {}",
                       prefix, k.clearance, case_name(k.unbalance_case), k.largest * to_length,
                       length, k.at_speed_rpm, k.allowed * to_length, length)});
    if (k.scaled_status == CheckStatus::kFail && k.scale_factor)
      out.push_back(
          {"clearance", fmt::format("{}clearance '{}'{}: scaled by Scc = {:.3g}, {:.4g} {} exceeds "
                                    "75 % of the radial clearance, {:.4g} {}",
                                    prefix, k.clearance, case_name(k.unbalance_case),
                                    *k.scale_factor, *k.scale_factor * k.largest * to_length,
                                    length, k.allowed * to_length, length)});
  }
  if (r.stability && r.stability->level1 &&
      r.stability->level1->verdict == Level1Verdict::kLevel2Required)
    out.push_back({"Level I", fmt::format("{}API 617 Level I screening: a Level II analysis is "
                                          "required ({})",
                                          prefix, r.stability->level1->reason)});
}

}  // namespace

std::vector<CriterionFailure> failed_criteria(const Case& c, const CaseResults& results) {
  std::vector<CriterionFailure> out;
  append_failures(c, results, "", out);
  for (std::size_t s = 0; s < results.bearing_sets.size() && s < c.bearing_sets.size(); ++s)
    append_failures(c, results.bearing_sets[s],
                    fmt::format("bearing set '{}': ", c.bearing_sets[s].name), out);
  return out;
}

}  // namespace rotor
