// Wittrick-Williams critical speeds (lib/include/rotor/analysis/critical_speeds.hpp) against closed
// forms, the full complex model's undamped response, and themselves under subdivision.
#include "rotor/analysis/critical_speeds.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotor/analysis/response_peaks.hpp"
#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/conventions.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::relatively_near;

constexpr double kE = 2.1e11, kRho = 7850.0;

Section steel_section(double length, double diameter, int elements = 1) {
  Section s;
  s.length = length;
  s.outer_diameter = diameter;
  s.area = circular_area(diameter, 0.0);
  s.second_moment = circular_second_moment(diameter, 0.0);
  s.material = {"steel", kE, kRho, 0.0};
  s.elements = elements;
  return s;
}

Bearing rigid_bearing(std::size_t node) {
  Bearing b;
  b.node = node;
  b.rigid = true;
  return b;
}

Bearing spring_bearing(std::size_t node, double kxx, double kyy) {
  Bearing b;
  b.node = node;
  b.spin_speeds = {0.0};
  b.coefficients.resize(1);
  b.coefficients[0].stiffness << kxx, 0.0, 0.0, kyy;
  return b;
}

// sqrt(EI / rho A) of the steel shaft of diameter d [m^2/s].
double beam_speed_factor(double diameter) {
  return std::sqrt(kE * circular_second_moment(diameter, 0.0) /
                   (kRho * circular_area(diameter, 0.0)));
}

// The n-th positive root of cos x cosh x = 1 (free-free and clamped-clamped beams), by Newton
// from (n + 1/2) pi, written here independently of the library.
double free_free_root(int n) {
  double x = (n + 0.5) * kPi;
  for (int i = 0; i < 50; ++i) {
    const double f = std::cos(x) * std::cosh(x) - 1.0;
    const double df = -std::sin(x) * std::cosh(x) + std::cos(x) * std::sinh(x);
    x -= f / df;
  }
  return x;
}

// A uniform shaft, L = 1.2 m, d = 0.05 m, in `pieces` sections of unequal length.
Rotor uniform_shaft(int pieces, int elements = 1) {
  Rotor rotor;
  const double length = 1.2;
  double used = 0.0;
  for (int i = 0; i < pieces; ++i) {
    const double l = i + 1 == pieces ? length - used : length / pieces * (1.0 + 0.3 * (i % 2));
    rotor.sections.push_back(steel_section(l, 0.05, elements));
    used += l;
  }
  return rotor;
}

// Pinned-pinned: Omega_n = (n pi / L)^2 sqrt(EI / rho A), n = 1..6. The WW count and bisection to
// 1e-12 leave only rounding: 1e-9 is the tolerance, with room to spare. One section
// passes the element poles x = 4.73, 7.85, ... on the way (the 6th root has x = 6 pi).
TEST(CriticalSpeeds, PinnedPinnedShaftMatchesClosedForm) {
  for (int pieces : {1, 3}) {
    Rotor rotor = uniform_shaft(pieces);
    rotor.bearings = {rigid_bearing(0), rigid_bearing(static_cast<std::size_t>(pieces))};
    const CriticalSpeeds result = critical_speeds(rotor, {0.0, 6, {}});
    ASSERT_EQ(result.spin_speeds.size(), 6u);
    EXPECT_EQ(result.status, CriticalSpeedStatus::kOk);
    EXPECT_EQ(result.zero_speed_modes, 0);
    for (int n = 1; n <= 6; ++n)
      EXPECT_TRUE(relatively_near(result.spin_speeds[n - 1],
                                  std::pow(n * kPi / 1.2, 2) * beam_speed_factor(0.05), 1e-9))
          << "pieces " << pieces << ", mode " << n;
  }
}

// Free-free: beta_n L = 4.7300, 7.8532, 10.9956 (roots of cos x cosh x = 1). The free rotor is
// held by two bearings of zero stiffness: nothing is added to D, and its two rigid-body modes sit
// at zero speed, reported as zero_speed_modes and not listed. With one section every free-free
// root lies exactly on the element's own clamped-clamped pole, the hardest case for the count.
TEST(CriticalSpeeds, FreeFreeShaftMatchesBetaL) {
  const double tabulated[3] = {4.7300, 7.8532, 10.9956};
  for (int pieces : {1, 2, 5}) {
    Rotor rotor = uniform_shaft(pieces);
    rotor.bearings = {spring_bearing(0, 0.0, 0.0),
                      spring_bearing(static_cast<std::size_t>(pieces), 0.0, 0.0)};
    const CriticalSpeeds result = critical_speeds(rotor, {0.0, 3, {}});
    ASSERT_EQ(result.spin_speeds.size(), 3u) << "pieces " << pieces;
    EXPECT_EQ(result.zero_speed_modes, 2);
    for (int n = 1; n <= 3; ++n) {
      const double beta_l = 1.2 * std::sqrt(result.spin_speeds[n - 1] / beam_speed_factor(0.05));
      EXPECT_TRUE(relatively_near(beta_l, free_free_root(n), 1e-8)) << "pieces " << pieces;
      EXPECT_NEAR(beta_l, tabulated[n - 1], 5e-5);  // the tabulated values' rounding
    }
  }
}

// Two spans on rigid supports, lengths 1 m and 1.0002 m, joined by a thin short piece (d/40,
// 0.1 m): two nearly independent pinned-pinned spans whose first critical speeds differ by 4e-4.
// Both are found, and the count between them says 2. Each lies within 1e-4 of its span's own
// pinned-pinned value (the joint's rotational restraint, about 1e-5 of the span's EI/L, moves
// them by far less).
TEST(CriticalSpeeds, CloseCriticalSpeedsAreBothFound) {
  Rotor rotor;
  rotor.sections = {steel_section(1.0, 0.05), steel_section(0.1, 0.05 / 40.0),
                    steel_section(1.0002, 0.05)};
  rotor.bearings = {rigid_bearing(0), rigid_bearing(1), rigid_bearing(2), rigid_bearing(3)};
  const double first = std::pow(kPi / 1.0002, 2) * beam_speed_factor(0.05);
  const double second = std::pow(kPi / 1.0, 2) * beam_speed_factor(0.05);
  CriticalSpeedSolver solver(rotor);
  EXPECT_EQ(solver.count_below(1.001 * second) - solver.count_below(0.999 * first), 2);
  const CriticalSpeeds result = solver.find(1.001 * second, 0);
  ASSERT_EQ(result.count_below_limit, 2);
  ASSERT_EQ(result.spin_speeds.size(), 2u);
  EXPECT_TRUE(relatively_near(result.spin_speeds[0], first, 1e-4));
  EXPECT_TRUE(relatively_near(result.spin_speeds[1], second, 1e-4));
  const double gap = (result.spin_speeds[1] - result.spin_speeds[0]) / result.spin_speeds[0];
  EXPECT_GT(gap, 1e-4);
  EXPECT_LT(gap, 1e-3);
}

// A stepped rotor with disks, springs and a rigid bearing.
Rotor stepped_rotor(int elements) {
  Rotor rotor;
  rotor.sections = {steel_section(0.3, 0.06, elements), steel_section(0.5, 0.08, elements),
                    steel_section(0.4, 0.05, elements), steel_section(0.2, 0.05, elements)};
  Disk heavy;
  heavy.node = 2;
  heavy.mass = 40.0;
  heavy.transverse_inertia = 0.4;
  heavy.polar_inertia = 0.7;  // I_P > I_T: a disk-like wheel
  Disk light;
  light.node = 4;
  light.mass = 8.0;
  light.transverse_inertia = 0.05;
  light.polar_inertia = 0.02;
  rotor.disks = {heavy, light};
  rotor.bearings = {spring_bearing(0, 2e7, 2e7), rigid_bearing(3)};
  rotor.unbalances = {{4, 1e-4, 0.0}, {2, 2e-4, 1.0}};
  return rotor;
}

// The exact method does not depend on the subdivision: one exact element per section (the solve
// mesh) and sections assembled from 3 and 10 exact elements (Discretization::kElements) give the
// same critical speeds to 1e-9 (the bisection tolerance is 1e-12; the rest is rounding).
TEST(CriticalSpeeds, SubdivisionDoesNotChangeCriticalSpeeds) {
  const CriticalSpeeds one = critical_speeds(stepped_rotor(1), {0.0, 8, {}});
  ASSERT_EQ(one.spin_speeds.size(), 8u);
  for (int elements : {3, 10}) {
    const Rotor rotor = stepped_rotor(elements);
    CriticalSpeedSolver solver(rotor, {}, Discretization::kElements);
    ASSERT_EQ(solver.mesh().elements.size(), elements * rotor.sections.size());
    const CriticalSpeeds many = solver.find(0.0, 8);
    ASSERT_EQ(many.spin_speeds.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k)
      EXPECT_TRUE(relatively_near(many.spin_speeds[k], one.spin_speeds[k], 1e-9))
          << elements << " elements, mode " << k + 1;
  }
}

// The count is the number of critical speeds below a speed: it steps by one at each.
TEST(CriticalSpeeds, CountStepsAtEachCriticalSpeed) {
  const Rotor rotor = stepped_rotor(1);
  CriticalSpeedSolver solver(rotor);
  const CriticalSpeeds result = solver.find(0.0, 6);
  ASSERT_EQ(result.spin_speeds.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(solver.count_below(result.spin_speeds[k] * (1.0 - 1e-9)), static_cast<int>(k));
    EXPECT_EQ(solver.count_below(result.spin_speeds[k] * (1.0 + 1e-9)), static_cast<int>(k + 1));
  }
  // max_rpm and count together: the speeds below the limit, at most `count`.
  const CriticalSpeeds limited =
      solver.find(0.5 * (result.spin_speeds[3] + result.spin_speeds[4]), 2);
  EXPECT_EQ(limited.count_below_limit, 4);
  EXPECT_EQ(limited.spin_speeds.size(), 2u);
}

// The undamped response of the full complex model (both planes, gyroscopic couple i omega Omega
// I_P between the slopes, no reduction) grows without bound exactly at the critical speeds. Its
// refined peaks (response_peaks, tolerance 1e-10) agree with them to 1e-6, which also checks the
// sign of the reduction's (I_T - I_P).
TEST(CriticalSpeeds, AgreeWithRefinedUndampedResponsePeaks) {
  Rotor rotor = stepped_rotor(1);
  rotor.bearings[0] = spring_bearing(0, 2e7, 2e7);
  const CriticalSpeeds criticals = critical_speeds(rotor, {0.0, 4, {}});
  ASSERT_EQ(criticals.spin_speeds.size(), 4u);
  std::vector<double> speeds;
  const double from = 0.5 * criticals.spin_speeds[0], to = 1.05 * criticals.spin_speeds[3];
  for (int i = 0; i < 3001; ++i) speeds.push_back(from + (to - from) * i / 3000.0);
  const UnbalanceResponse response = unbalance_response(rotor, speeds);
  UnbalanceResponseSolver solver(rotor);
  std::vector<double> peaks;
  for (std::size_t node = 0; node < rotor.node_count(); ++node)
    for (const ResponsePeak& p : response_peaks(solver, response, node))
      if (p.unbounded) peaks.push_back(p.spin_speed);
  for (double critical : criticals.spin_speeds) {
    double nearest = peaks.empty() ? 0.0 : peaks.front();
    for (double p : peaks)
      if (std::abs(p - critical) < std::abs(nearest - critical)) nearest = p;
    EXPECT_TRUE(relatively_near(nearest, critical, 1e-6));
  }
  for (double p : peaks) {
    double nearest = criticals.spin_speeds.front();
    for (double c : criticals.spin_speeds)
      if (std::abs(p - c) < std::abs(p - nearest)) nearest = c;
    EXPECT_TRUE(relatively_near(p, nearest, 1e-6)) << "a response peak that is not critical";
  }
}

// Gyroscopic sign: the disk's slope enters with (I_T - I_P). A disk with I_P > I_T raises every
// critical speed against the same disk without the couple (gyroscopic = false), and equals a disk
// with no couple and I_T replaced by I_T - I_P (to the bisection tolerance).
TEST(CriticalSpeeds, DiskWithPolarAboveTransverseInertiaStiffens) {
  const Rotor gyro = stepped_rotor(1);
  Rotor plain = gyro;
  for (Disk& d : plain.disks) d.gyroscopic = false;
  Rotor reduced = plain;
  for (Disk& d : reduced.disks) d.transverse_inertia -= d.polar_inertia;
  const CriticalSpeeds with = critical_speeds(gyro, {0.0, 4, {}});
  const CriticalSpeeds without = critical_speeds(plain, {0.0, 4, {}});
  const CriticalSpeeds equivalent = critical_speeds(reduced, {0.0, 4, {}});
  ASSERT_EQ(with.spin_speeds.size(), 4u);
  ASSERT_EQ(without.spin_speeds.size(), 4u);
  ASSERT_EQ(equivalent.spin_speeds.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_GE(with.spin_speeds[k], without.spin_speeds[k]) << "mode " << k + 1;
    EXPECT_TRUE(relatively_near(with.spin_speeds[k], equivalent.spin_speeds[k], 1e-11));
  }
  // The heavy disk (I_P - I_T = 0.3 kg m^2) stiffens some mode measurably.
  double largest_rise = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    largest_rise = std::max(largest_rise, with.spin_speeds[k] / without.spin_speeds[k] - 1.0);
  EXPECT_GT(largest_rise, 0.01);
}

// Anisotropic bearings: the option picks kxx, kyy or their mean; the mean lies between.
TEST(CriticalSpeeds, BearingStiffnessChoice) {
  Rotor rotor = uniform_shaft(2);
  rotor.bearings = {spring_bearing(0, 1e6, 4e6), spring_bearing(2, 1e6, 4e6)};
  auto first = [&](BearingStiffnessChoice choice) {
    CriticalSpeedOptions options;
    options.bearing_stiffness = choice;
    return critical_speeds(rotor, {0.0, 1, options}).spin_speeds.at(0);
  };
  const double xx = first(BearingStiffnessChoice::kXX), yy = first(BearingStiffnessChoice::kYY);
  const double mean = first(BearingStiffnessChoice::kMean);
  EXPECT_LT(xx, mean);
  EXPECT_LT(mean, yy);
  // The isotropic rotor with k = 2.5e6 is the mean's rotor.
  rotor.bearings = {spring_bearing(0, 2.5e6, 2.5e6), spring_bearing(2, 2.5e6, 2.5e6)};
  EXPECT_DOUBLE_EQ(critical_speeds(rotor, {0.0, 1, {}}).spin_speeds.at(0), mean);
}

// An overhung rotor on one support: one zero-speed (conical about the support) mode.
TEST(CriticalSpeeds, OneSupportLeavesOneZeroSpeedMode) {
  Rotor rotor = uniform_shaft(2);
  rotor.bearings = {rigid_bearing(0)};
  CriticalSpeedSolver solver(rotor);
  EXPECT_EQ(solver.zero_speed_modes(), 1);
  // Pinned-free beam: roots of tan x = tanh x, x1 = 3.9266 (the first elastic mode).
  const CriticalSpeeds result = solver.find(0.0, 1);
  ASSERT_EQ(result.spin_speeds.size(), 1u);
  const double beta_l = 1.2 * std::sqrt(result.spin_speeds[0] / beam_speed_factor(0.05));
  EXPECT_NEAR(beta_l, 3.926602, 1e-6);
}

}  // namespace
}  // namespace rotor
