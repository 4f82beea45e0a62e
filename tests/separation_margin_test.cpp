// Amplification factor (half-power bandwidth) and API 684 separation margins
// (lib/include/rotor/analysis/separation_margin.hpp).
#include "rotor/analysis/separation_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rotor/analysis/response_peaks.hpp"

namespace rotor {
namespace {

// The unbalance response of a single-degree-of-freedom rotor (a Jeffcott rotor on rigid
// supports), natural frequency wn and damping ratio zeta, as a circular forward orbit:
// X = r^2 / (1 - r^2 + 2 i zeta r), Y = -i X, r = Omega / wn.
NodeDisplacementFunction jeffcott(double wn, double zeta) {
  return [=](double speed, std::size_t, std::complex<double>* x, std::complex<double>* y) {
    const double r = speed / wn;
    *x = r * r / std::complex<double>(1.0 - r * r, 2.0 * zeta * r);
    *y = std::complex<double>(0.0, -1.0) * *x;
    return SolveStatus::kOk;
  };
}

UnbalanceResponse sweep(const NodeDisplacementFunction& f, double lo, double hi, int n) {
  UnbalanceResponse r;
  r.node_count = 1;
  for (int k = 0; k < n; ++k) {
    const double s = lo + (hi - lo) * k / (n - 1);
    std::complex<double> x, y;
    f(s, 0, &x, &y);
    r.spin_speeds.push_back(s);
    r.status.push_back(SolveStatus::kOk);
    r.rcond.push_back(1.0);
    r.x.push_back(x);
    r.y.push_back(y);
  }
  return r;
}

TEST(HalfPowerBand, JeffcottRotorHasAmplificationFactorOneOverTwoZeta) {
  for (double zeta : {0.01, 0.02, 0.05}) {
    const double wn = 100.0;
    const NodeDisplacementFunction f = jeffcott(wn, zeta);
    const UnbalanceResponse r = sweep(f, 20.0, 200.0, 181);
    const std::vector<ResponsePeak> peaks = response_peaks(f, false, r, 0);
    ASSERT_EQ(peaks.size(), 1u);
    const HalfPowerBand band = half_power_band(f, r, peaks[0]);
    ASSERT_EQ(band.status, HalfPowerBand::Status::kFound);
    // Q = 1 / (2 zeta) holds to first order in zeta for this response (the r^2 numerator and the
    // peak's shift to wn / sqrt(1 - 2 zeta^2) move it by O(zeta)): 2 zeta relative is the bound.
    EXPECT_NEAR(band.amplification_factor, 1.0 / (2.0 * zeta), 2.0 * zeta / (2.0 * zeta))
        << "zeta " << zeta;
    // The band's edges are where the amplitude is peak / sqrt(2), checked on the closed form.
    for (double edge : {band.lower_speed, band.upper_speed}) {
      std::complex<double> x, y;
      f(edge, 0, &x, &y);
      EXPECT_NEAR(std::abs(x), peaks[0].major / std::sqrt(2.0), 1e-8 * peaks[0].major);
    }
  }
}

TEST(HalfPowerBand, NotFoundWhenTheSweepEndsFirst) {
  const NodeDisplacementFunction f = jeffcott(100.0, 0.05);
  const UnbalanceResponse r = sweep(f, 97.0, 200.0, 104);  // starts above the lower edge
  const std::vector<ResponsePeak> peaks = response_peaks(f, false, r, 0);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(half_power_band(f, r, peaks[0]).status, HalfPowerBand::Status::kOutsideSweep);
}

TEST(HalfPowerBand, UnboundedPeakHasInfiniteAmplification) {
  ResponsePeak peak;
  peak.unbounded = true;
  const HalfPowerBand band = half_power_band(jeffcott(1.0, 0.0), UnbalanceResponse{}, peak);
  EXPECT_EQ(band.status, HalfPowerBand::Status::kUnbounded);
  EXPECT_TRUE(std::isinf(band.amplification_factor));
}

TEST(RequiredSeparationMargin, FollowsApi684) {
  // AF < 2.5: none. AF = 3: 17 (1 - 1/1.5) = 5.667 % below, 15.667 % above.
  EXPECT_EQ(required_separation_margin(2.4, false), 0.0);
  EXPECT_NEAR(required_separation_margin(3.0, false), 17.0 / 3.0, 1e-12);
  EXPECT_NEAR(required_separation_margin(3.0, true), 10.0 + 17.0 / 3.0, 1e-12);
  // At AF = 2.5 the formula is zero (continuous with "none" below it).
  EXPECT_NEAR(required_separation_margin(2.5, false), 0.0, 1e-12);
  // Large AF: capped at 16 % below and 26 % above.
  EXPECT_EQ(required_separation_margin(50.0, false), 16.0);
  EXPECT_EQ(required_separation_margin(50.0, true), 26.0);
  EXPECT_EQ(required_separation_margin(std::numeric_limits<double>::infinity(), false), 16.0);
}

TEST(SeparationMargin, PositionAndVerdict) {
  HalfPowerBand band;
  band.status = HalfPowerBand::Status::kFound;
  band.amplification_factor = 10.0;  // required 16 % below (capped), 26 % above
  const SpeedRange range{1000.0, 1200.0};
  const SeparationMargin below = separation_margin(800.0, band, range);
  EXPECT_EQ(below.position, SeparationMargin::Position::kBelow);
  EXPECT_NEAR(below.margin_percent, 20.0, 1e-12);
  EXPECT_TRUE(below.passes);
  const SeparationMargin above = separation_margin(1400.0, band, range);
  EXPECT_EQ(above.position, SeparationMargin::Position::kAbove);
  EXPECT_NEAR(above.margin_percent, 100.0 * 200.0 / 1200.0, 1e-12);
  EXPECT_FALSE(above.passes);  // 16.7 % < 26 %
  EXPECT_FALSE(separation_margin(1100.0, band, range).passes);
  band.amplification_factor = 2.0;  // critically damped: passes anywhere
  EXPECT_TRUE(separation_margin(1100.0, band, range).passes);
}

// Two peaks closer than their half-power bands: between the lower peak (near 100) and the
// higher one (near 104) the response never falls to the lower peak / sqrt(2), it rises above it:
// kMerged, not kOutsideSweep (the sweep covers both sides), and the margin's AF is unknown.
TEST(HalfPowerBand, MergedWhenAHigherPeakRisesBeforeTheHalfPowerPoint) {
  const NodeDisplacementFunction f = [](double s, std::size_t, std::complex<double>* x,
                                        std::complex<double>* y) {
    const double a = (s - 100.0) / 2.0, b = (s - 104.0) / 2.0;
    *x = 1.0 / (1.0 + a * a) + 1.2 / (1.0 + b * b);
    *y = std::complex<double>(0.0, -1.0) * *x;
    return SolveStatus::kOk;
  };
  const UnbalanceResponse r = sweep(f, 80.0, 130.0, 201);
  const std::vector<ResponsePeak> peaks = response_peaks(f, false, r, 0);
  ASSERT_EQ(peaks.size(), 2u);
  const HalfPowerBand band = half_power_band(f, r, peaks[0]);
  EXPECT_EQ(band.status, HalfPowerBand::Status::kMerged);
  const SeparationMargin sm = separation_margin(peaks[0].spin_speed, band, {200.0, 300.0});
  EXPECT_FALSE(sm.amplification_known);
}

}  // namespace
}  // namespace rotor
