#pragma once
// Amplification factor and separation margin of a response peak, checked against API 684's
// criteria for the unbalance response.
#include <cstddef>

#include "rotor/analysis/response_peaks.hpp"
#include "rotor/analysis/unbalance_response.hpp"

namespace rotor {

// The half-power (-3 dB) band of a response peak: the speeds N1 < Nc < N2 on either side of the
// peak at which the major semi-axis has fallen to peak / sqrt(2), and the amplification factor
// AF = Nc / (N2 - N1) (API 684, "half-power bandwidth method"; for a single lightly damped mode
// AF = 1 / (2 zeta), the quality factor Q).
struct HalfPowerBand {
  // kFound; kUnbounded for an undamped resonance (AF infinite); kOutsideSweep when the sweep
  // ends on one side before the response falls to peak / sqrt(2); kMerged when on one side the
  // response rises above the peak (or meets a singular speed, another mode's pole) before it
  // falls to peak / sqrt(2): two modes' peaks merged, with no half-power point between them.
  // Without kFound or kUnbounded, AF cannot be read from this response.
  enum class Status { kFound, kUnbounded, kOutsideSweep, kMerged };
  Status status = Status::kOutsideSweep;
  double lower_speed = 0.0;  // N1 [rad/s]
  double upper_speed = 0.0;  // N2 [rad/s]
  double amplification_factor = 0.0;
};

// The band of `peak` (a peak of `response` at peak.node): the grid is walked outward from the
// peak to the first point below peak / sqrt(2) and the crossing refined by bisection on
// `displacement` (a fresh solve) to 1e-10 relative in speed.
HalfPowerBand half_power_band(const NodeDisplacementFunction& displacement,
                              const UnbalanceResponse& response,
                              const ResponsePeak& peak);

// An operating speed range [rad/s], min <= max.
struct SpeedRange {
  double min_speed = 0.0;
  double max_speed = 0.0;
};

// The separation margin a peak needs and has, after API 684 (2nd ed., 2005, section 2.7.3, the
// criteria of API 617 7th ed. 2.6.2.10 for the unbalance response):
// - AF < 2.5: the peak is critically damped; no separation margin is required.
// - AF >= 2.5, peak below the operating range: SM >= min(16, 17 (1 - 1 / (AF - 1.5))) % of the
//   minimum operating speed;
// - AF >= 2.5, peak above it: SM >= min(26, 10 + 17 (1 - 1 / (AF - 1.5))) % of the maximum
//   continuous speed;
// - AF >= 2.5, peak inside it: fails (a margin cannot be met).
// An undamped (unbounded) peak has AF = infinity: 16 % below, 26 % above.
struct SeparationMargin {
  enum class Position { kBelow, kInside, kAbove };
  Position position = Position::kBelow;
  bool amplification_known = false;  // false when the half-power band was not found
  bool critically_damped = false;    // AF < 2.5
  double margin_percent = 0.0;       // actual SM [%]: distance to the nearer operating limit
  double required_percent = 0.0;     // [%]; 0 when critically damped
  bool passes = false;               // meaningful only when amplification_known
};

// `band.amplification_factor` with `band.status`; peak speed `peak_speed` [rad/s].
SeparationMargin separation_margin(double peak_speed,
                                   const HalfPowerBand& band,
                                   const SpeedRange& operating);

// API 684's required margin [%] for amplification factor `af` (may be infinite), for a peak below
// (`above` false) or above the operating range.
double required_separation_margin(double af, bool above);

}  // namespace rotor
