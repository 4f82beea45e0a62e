#include "rotor/plot/scale.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "rotor/plot/axis.hpp"
#include "rotor/plot/plot_frame.hpp"

namespace rotor::plot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

TEST(Scale, LinearMapsDomainOntoUnitInterval) {
  const Scale s({2.0, 6.0}, ScaleKind::kLinear);
  EXPECT_DOUBLE_EQ(s.to_unit(2.0), 0.0);
  EXPECT_DOUBLE_EQ(s.to_unit(6.0), 1.0);
  EXPECT_DOUBLE_EQ(s.to_unit(3.0), 0.25);
  EXPECT_DOUBLE_EQ(s.from_unit(0.75), 5.0);
}

TEST(Scale, ReversedDomainRunsBackwards) {
  const Scale s({6.0, 2.0}, ScaleKind::kLinear);
  EXPECT_DOUBLE_EQ(s.to_unit(6.0), 0.0);
  EXPECT_DOUBLE_EQ(s.to_unit(2.0), 1.0);
  EXPECT_DOUBLE_EQ(s.from_unit(s.to_unit(4.5)), 4.5);
}

TEST(Scale, LogIsLinearInDecades) {
  const Scale s({1.0, 100.0}, ScaleKind::kLog10);
  EXPECT_DOUBLE_EQ(s.to_unit(10.0), 0.5);
  EXPECT_NEAR(s.from_unit(0.25), std::sqrt(10.0), 1e-12);
  EXPECT_TRUE(std::isnan(s.to_unit(0.0)));
  EXPECT_TRUE(std::isnan(s.to_unit(-5.0)));
  EXPECT_FALSE(s.accepts(kNaN));
  EXPECT_FALSE(s.accepts(kInf));
}

TEST(Scale, DegenerateDomainDoesNotDivideByZero) {
  const Scale s({3.0, 3.0}, ScaleKind::kLinear);
  EXPECT_DOUBLE_EQ(s.to_unit(3.0), 0.5);
  const Scale bad_log({-1.0, 10.0}, ScaleKind::kLog10);
  EXPECT_TRUE(std::isfinite(bad_log.to_unit(5.0)));
}

TEST(NiceDomain, EmptyDataFallsBack) {
  const std::vector<double> none;
  const Domain lin = nice_domain(none, ScaleKind::kLinear);
  EXPECT_EQ(lin.lo, 0.0);
  EXPECT_EQ(lin.hi, 1.0);
  const Domain log = nice_domain(none, ScaleKind::kLog10);
  EXPECT_EQ(log.lo, 1.0);
  EXPECT_EQ(log.hi, 10.0);
}

TEST(NiceDomain, SkipsNanAndInfinities) {
  const std::vector<double> v = {kNaN, 1.0, kInf, 3.0, -kInf};
  const Domain d = nice_domain(v, ScaleKind::kLinear);
  EXPECT_LE(d.lo, 1.0);
  EXPECT_GE(d.hi, 3.0);
  EXPECT_GT(d.lo, 0.5);
  EXPECT_LT(d.hi, 3.5);
}

TEST(NiceDomain, AllInvalidIsLikeEmpty) {
  const std::vector<double> v = {kNaN, kInf, -1.0, 0.0};
  const Domain d = nice_domain(v, ScaleKind::kLog10);
  EXPECT_EQ(d.lo, 1.0);
  EXPECT_EQ(d.hi, 10.0);
}

TEST(NiceDomain, LogSkipsNonPositive) {
  const std::vector<double> v = {-3.0, 0.0, 2e-4, 5e-2};
  const Domain d = nice_domain(v, ScaleKind::kLog10);
  EXPECT_DOUBLE_EQ(d.lo, 2e-4);
  EXPECT_DOUBLE_EQ(d.hi, 5e-2);
}

TEST(NiceDomain, RoundsLinearOutwardToSteps) {
  const std::vector<double> v = {1000.0, 14000.0};
  const Domain d = nice_domain(v, ScaleKind::kLinear);
  EXPECT_DOUBLE_EQ(d.lo, 0.0);
  EXPECT_DOUBLE_EQ(d.hi, 14000.0);
}

TEST(NiceDomain, PaddingDoesNotCrossZero) {
  const std::vector<double> v = {0.0, 10.0};
  const Domain d = nice_domain(v, ScaleKind::kLinear, 0.05);
  EXPECT_DOUBLE_EQ(d.lo, 0.0);
  EXPECT_GT(d.hi, 10.0);
}

TEST(NiceDomain, SinglePointIsWidened) {
  const std::vector<double> five = {5.0};
  const Domain d = nice_domain(five, ScaleKind::kLinear);
  EXPECT_LT(d.lo, 5.0);
  EXPECT_GT(d.hi, 5.0);
  const std::vector<double> zero = {0.0, 0.0};
  const Domain z = nice_domain(zero, ScaleKind::kLinear);
  EXPECT_DOUBLE_EQ(z.lo, -1.0);
  EXPECT_DOUBLE_EQ(z.hi, 1.0);
}

TEST(NiceDomain, SinglePointOnLogTakesItsDecade) {
  const std::vector<double> three = {3.0};
  const Domain d = nice_domain(three, ScaleKind::kLog10);
  EXPECT_DOUBLE_EQ(d.lo, 1.0);
  EXPECT_DOUBLE_EQ(d.hi, 10.0);
  const std::vector<double> hundred = {100.0};
  const Domain h = nice_domain(hundred, ScaleKind::kLog10);
  EXPECT_NEAR(h.lo, 10.0, 1e-12);
  EXPECT_NEAR(h.hi, 1000.0, 1e-9);
}

TEST(NiceDomain, ManyDecadesRoundToWholeDecades) {
  const std::vector<double> v = {3e-12, 0.4};
  const Domain d = nice_domain(v, ScaleKind::kLog10);
  EXPECT_NEAR(d.lo, 1e-12, 1e-24);
  EXPECT_NEAR(d.hi, 1.0, 1e-12);
}

TEST(NiceDomain, TinyRangeStaysOrdered) {
  const std::vector<double> v = {1.0 - 1e-12, 1.0 + 1e-12};
  const Domain d = nice_domain(v, ScaleKind::kLinear);
  EXPECT_LT(d.lo, d.hi);
  EXPECT_LE(d.lo, v[0]);
  EXPECT_GE(d.hi, v[1]);
  EXPECT_LT(d.hi - d.lo, 1e-10);
}

TEST(NiceDomain, ReversedOrderOfValuesDoesNotMatter) {
  const std::vector<double> a = {9.0, 1.0, 4.0};
  const std::vector<double> b = {1.0, 4.0, 9.0};
  EXPECT_EQ(nice_domain(a, ScaleKind::kLinear).lo, nice_domain(b, ScaleKind::kLinear).lo);
  EXPECT_EQ(nice_domain(a, ScaleKind::kLinear).hi, nice_domain(b, ScaleKind::kLinear).hi);
}

TEST(NiceDomain, ValuesCloserThanDoublesResolveAreWidenedLikeOneValue) {
  // `speeds = [5000, 5000.000000000001]`: one ulp apart; ticking that span hung the locator.
  const std::vector<double> speeds = {5000.0, 5000.000000000001};
  const Domain d = nice_domain(speeds, ScaleKind::kLinear);
  EXPECT_TRUE(resolvable(d));
  EXPECT_LE(d.lo, 4500.0);
  EXPECT_GE(d.hi, 5500.0);
  const std::vector<double> far = {1e16, 1.000000000000001e16};
  EXPECT_TRUE(resolvable(nice_domain(far, ScaleKind::kLinear)));
}

TEST(AxisDomain, FixedRangeBelowDoubleResolutionIsWidenedAroundItsCentre) {
  Axis y;
  y.range = Domain{1.0, 1.0000000000000004};
  const std::vector<double> none;
  const Domain d = axis_domain(y, none, 0.0);
  EXPECT_TRUE(resolvable(d));
  EXPECT_LT(d.lo, 1.0);
  EXPECT_GT(d.hi, 1.0000000000000004);
  EXPECT_NEAR(d.hi - d.lo, 2.0 * kMinRelativeSpan, 1e-15);
  // Reversed stays reversed; a log axis stays positive.
  y.range = Domain{1.0000000000000006e17, 1e17};
  const Domain r = axis_domain(y, none, 0.0);
  EXPECT_GT(r.lo, r.hi);
  y.kind = ScaleKind::kLog10;
  y.range = Domain{1e-300, 1.0000000000000002e-300};
  const Domain l = axis_domain(y, none, 0.0);
  EXPECT_GT(l.lo, 0.0);
  EXPECT_TRUE(resolvable(l));
  // A range that doubles resolve is kept exactly.
  y.kind = ScaleKind::kLinear;
  y.range = Domain{1.0 - 1e-12, 1.0 + 1e-12};
  EXPECT_EQ(axis_domain(y, none, 0.0).lo, 1.0 - 1e-12);
}

}  // namespace
}  // namespace rotor::plot
