#include "rotor/analysis/separation_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotor {
namespace {

// |major| at `speed` from a fresh solve; +infinity when singular (the pole itself).
double major_at(const NodeDisplacementFunction& displacement, double speed, std::size_t node) {
  std::complex<double> x, y;
  if (displacement(speed, node, &x, &y) == SolveStatus::kSingular)
    return std::numeric_limits<double>::infinity();
  return whirl_orbit(x, y).major;
}

// Walks the grid from `start` by `step` (+1 or -1) to the first point below `level`, then
// bisects between it and its predecessor. Returns NaN when no such point exists in the sweep
// (`*merged` false) or the response rises above the peak or meets a singular speed first
// (another mode's peak; `*merged` true).
double crossing(const NodeDisplacementFunction& displacement,
                const UnbalanceResponse& r,
                const ResponsePeak& peak,
                double level,
                int step,
                bool* merged) {
  *merged = false;
  // The grid point just on this side of the refined peak.
  const auto& s = r.spin_speeds;
  std::ptrdiff_t k = std::lower_bound(s.begin(), s.end(), peak.spin_speed) - s.begin();
  if (step < 0) --k;
  double inside = peak.spin_speed;
  for (; k >= 0 && k < static_cast<std::ptrdiff_t>(s.size()); k += step) {
    const auto index = static_cast<std::size_t>(k);
    const double value =
        r.status[index] == SolveStatus::kSingular ? 0.0 : r.orbit(index, peak.node).major;
    if (r.status[index] == SolveStatus::kSingular || value > peak.major * (1.0 + 1e-9)) {
      *merged = true;
      return std::nan("");
    }
    if (value < level) {
      double a = inside, b = s[index];  // major(a) >= level > major(b)
      while (std::abs(b - a) > 1e-10 * peak.spin_speed) {
        const double mid = 0.5 * (a + b);
        (major_at(displacement, mid, peak.node) >= level ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    inside = s[index];
  }
  return std::nan("");
}

}  // namespace

HalfPowerBand half_power_band(const NodeDisplacementFunction& displacement,
                              const UnbalanceResponse& response,
                              const ResponsePeak& peak) {
  HalfPowerBand band;
  if (peak.unbounded) {
    band.status = HalfPowerBand::Status::kUnbounded;
    band.amplification_factor = std::numeric_limits<double>::infinity();
    return band;
  }
  const double level = peak.major / std::sqrt(2.0);
  bool lower_merged = false, upper_merged = false;
  const double lower = crossing(displacement, response, peak, level, -1, &lower_merged);
  const double upper = crossing(displacement, response, peak, level, +1, &upper_merged);
  if (lower_merged || upper_merged) band.status = HalfPowerBand::Status::kMerged;
  if (std::isnan(lower) || std::isnan(upper) || upper <= lower) return band;
  band.status = HalfPowerBand::Status::kFound;
  band.lower_speed = lower;
  band.upper_speed = upper;
  band.amplification_factor = peak.spin_speed / (upper - lower);
  return band;
}

double required_separation_margin(double af, bool above) {
  if (af < 2.5) return 0.0;
  // 1 / (AF - 1.5) -> 0 as AF -> infinity, which the formula handles as it stands.
  const double base = 17.0 * (1.0 - 1.0 / (af - 1.5));
  return above ? std::min(26.0, 10.0 + base) : std::min(16.0, base);
}

SeparationMargin separation_margin(double peak_speed,
                                   const HalfPowerBand& band,
                                   const SpeedRange& operating) {
  SeparationMargin sm;
  if (peak_speed < operating.min_speed) {
    sm.position = SeparationMargin::Position::kBelow;
    sm.margin_percent = 100.0 * (operating.min_speed - peak_speed) / operating.min_speed;
  } else if (peak_speed > operating.max_speed) {
    sm.position = SeparationMargin::Position::kAbove;
    sm.margin_percent = 100.0 * (peak_speed - operating.max_speed) / operating.max_speed;
  } else {
    sm.position = SeparationMargin::Position::kInside;
    sm.margin_percent =
        -100.0 * std::min(peak_speed - operating.min_speed, operating.max_speed - peak_speed) /
        operating.max_speed;
  }
  sm.amplification_known = band.status == HalfPowerBand::Status::kFound ||
                           band.status == HalfPowerBand::Status::kUnbounded;
  if (!sm.amplification_known) return sm;
  const double af = band.amplification_factor;
  sm.critically_damped = af < 2.5;
  if (sm.critically_damped) {
    sm.passes = true;
    return sm;
  }
  if (sm.position == SeparationMargin::Position::kInside) {
    sm.required_percent = required_separation_margin(af, false);
    sm.passes = false;
    return sm;
  }
  sm.required_percent =
      required_separation_margin(af, sm.position == SeparationMargin::Position::kAbove);
  sm.passes = sm.margin_percent >= sm.required_percent;
  return sm;
}

}  // namespace rotor
