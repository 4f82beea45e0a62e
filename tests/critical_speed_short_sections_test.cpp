// Wittrick-Williams critical speeds of rotors with very short sections, and with very many
// (critical_speeds.hpp, "Members"). A short section between two long ones, assembled as an element
// of its own, used to move or lose critical speeds under status "ok" (the reliability issue: a
// 30 um section in a 1 m shaft moved mode 1 by 8 %; 8190 equal sections moved it by 10 %). Each
// test compares against something independent of the member scheme: a closed form written here,
// or the same physical rotor without the extra nodes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rotor/analysis/critical_speeds.hpp"
#include "rotor/conventions.hpp"
#include "support/test_rotors.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::relatively_near;
using rotor::testing::rigid_bearing;
using rotor::testing::spring_bearing;
using rotor::testing::steel_section;

constexpr double kE = 2.1e11, kRho = 7850.0;  // those of steel_section (test_rotors.hpp)

// A rotor described by positions instead of node numbers, so that sections can be split without
// renumbering point effects: shaft pieces (length, diameter) left to right, and disks and
// bearings at the junctions given by their index in the original list of junctions.
struct RotorSpec {
  struct Piece {
    double length, diameter;
  };
  struct PointDisk {
    std::size_t junction;
    double mass, transverse_inertia, polar_inertia;
  };
  struct PointBearing {
    std::size_t junction;
    double stiffness;  // 0 = rigid
  };
  std::vector<Piece> pieces;
  std::vector<PointDisk> disks;
  std::vector<PointBearing> bearings;
};

// Builds the rotor, with each piece split at the fractions `splits[i]` (ascending, inside (0, 1))
// into sections of the same diameter: the same physical rotor with more nodes.
Rotor build(const RotorSpec& spec, const std::vector<std::vector<double>>& splits = {}) {
  Rotor rotor;
  std::vector<std::size_t> node_of_junction{0};
  for (std::size_t i = 0; i < spec.pieces.size(); ++i) {
    const RotorSpec::Piece& p = spec.pieces[i];
    double at = 0.0;
    if (i < splits.size())
      for (double f : splits[i]) {
        rotor.sections.push_back(steel_section(p.length * (f - at), p.diameter));
        at = f;
      }
    rotor.sections.push_back(steel_section(p.length * (1.0 - at), p.diameter));
    node_of_junction.push_back(rotor.sections.size());
  }
  for (const RotorSpec::PointDisk& d : spec.disks) {
    Disk disk;
    disk.node = node_of_junction[d.junction];
    disk.mass = d.mass;
    disk.transverse_inertia = d.transverse_inertia;
    disk.polar_inertia = d.polar_inertia;
    rotor.disks.push_back(disk);
  }
  for (const RotorSpec::PointBearing& b : spec.bearings)
    rotor.bearings.push_back(b.stiffness > 0.0
                                 ? spring_bearing(node_of_junction[b.junction], b.stiffness)
                                 : rigid_bearing(node_of_junction[b.junction]));
  return rotor;
}

// The review's shaft: 1 m x 50 mm steel on two 1e7 N/m bearings at its ends.
RotorSpec review_shaft() {
  RotorSpec spec;
  spec.pieces = {{0.5, 0.05}, {0.5, 0.05}};
  spec.bearings = {{0, 1e7}, {2, 1e7}};
  return spec;
}

// The first `count` critical speeds of a uniform free beam of length L on two equal end springs
// k, from its characteristic equation, written here without the library: w = a cos(lz) +
// b sin(lz) + c cosh(lz) + d sinh(lz) with w''(0) = w''(L) = 0, E I w'''(0) = -k w(0),
// E I w'''(L) = k w(L); the 4 x 4 determinant is scanned in small steps of lambda L for sign
// changes and each change bisected to rounding.
std::vector<double> spring_supported_beam(double length, double diameter, double k, int count) {
  const double ei = kE * circular_second_moment(diameter, 0.0);
  const double rho_a = kRho * circular_area(diameter, 0.0);
  auto det = [&](double x) {  // x = lambda L
    const double l = x / length, l3 = l * l * l, c = std::cos(x), s = std::sin(x),
                 ch = std::cosh(x), sh = std::sinh(x);
    Eigen::Matrix4d m;
    // Rows: w''(0), E I w'''(0) + k w(0), w''(L), E I w'''(L) - k w(L); columns a, b, c, d.
    // w'' = l^2 (-a cos - b sin + c cosh + d sinh), w''' = l^3 (a sin - b cos + c sinh + d cosh).
    m << -1.0, 0.0, 1.0, 0.0,     //
        k, -ei * l3, k, ei * l3,  //
        -c, -s, ch, sh,           //
        ei * l3 * s - k * c, -ei * l3 * c - k * s, ei * l3 * sh - k * ch, ei * l3 * ch - k * sh;
    return m.determinant() / std::cosh(x);  // scaled: the entries grow as cosh x
  };
  std::vector<double> speeds;
  const double step = 1e-3;
  double a = step, fa = det(a);
  for (double b = 2 * step; static_cast<int>(speeds.size()) < count; b += step) {
    const double fb = det(b);
    if ((fa < 0.0) != (fb < 0.0)) {
      double lo = a, hi = b, flo = fa;
      for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi), fm = det(mid);
        if ((fm < 0.0) == (flo < 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      const double lambda = 0.5 * (lo + hi) / length;
      speeds.push_back(lambda * lambda * std::sqrt(ei / rho_a));
    }
    a = b;
    fa = fb;
  }
  return speeds;
}

// The review's numbers first: the shaft without a short section against the characteristic
// equation (5413.5 / 15716.2 / 26276.6 rpm in the review), then with a section of 30 um, 10 um,
// 1 um and 1 nm in the middle (a split: the same physical rotor). Before the fix these read
// +8 %, +17 % and then wrong modes, all "ok". 1e-9 is the tolerance; the scan-and-
// bisect reference is good to ~1e-13.
TEST(CriticalSpeedShortSections, ReviewShaftWithAShortMiddleSection) {
  const std::vector<double> reference = spring_supported_beam(1.0, 0.05, 1e7, 3);
  EXPECT_NEAR(reference[0] * 60.0 / (2.0 * kPi), 5413.5, 0.1);
  EXPECT_NEAR(reference[1] * 60.0 / (2.0 * kPi), 15716.2, 0.1);
  EXPECT_NEAR(reference[2] * 60.0 / (2.0 * kPi), 26276.6, 0.1);
  for (double tiny : {0.0, 30e-6, 10e-6, 1e-6, 1e-9}) {
    RotorSpec spec = review_shaft();
    std::vector<std::vector<double>> splits;
    if (tiny > 0.0)
      splits = {{}, {tiny / 0.5}};  // a piece of `tiny` at the start of the right half
    const CriticalSpeeds result = critical_speeds(build(spec, splits), {0.0, 3, {}});
    EXPECT_EQ(result.status, CriticalSpeedStatus::kOk) << tiny << " m: " << result.note;
    ASSERT_EQ(result.spin_speeds.size(), 3u);
    for (int n = 0; n < 3; ++n)
      EXPECT_TRUE(relatively_near(result.spin_speeds[n], reference[n], 1e-9))
          << "section of " << tiny << " m, mode " << n + 1;
  }
}

// Rigid supports: the pinned-pinned closed form (n pi / L)^2 sqrt(E I / rho A), with a short
// section anywhere (before: 6096.16 against 6092.98 rpm).
TEST(CriticalSpeedShortSections, PinnedShaftWithShortSectionsMatchesClosedForm) {
  const double factor =
      std::sqrt(kE * circular_second_moment(0.05, 0.0) / (kRho * circular_area(0.05, 0.0)));
  for (double tiny : {30e-6, 1e-6, 1e-9}) {
    for (double where : {0.1, 0.5, 0.97}) {
      RotorSpec spec;
      spec.pieces = {{1.0, 0.05}};
      spec.bearings = {{0, 0.0}, {1, 0.0}};
      const CriticalSpeeds result =
          critical_speeds(build(spec, {{where, where + tiny}}), {0.0, 4, {}});
      EXPECT_EQ(result.status, CriticalSpeedStatus::kOk);
      ASSERT_EQ(result.spin_speeds.size(), 4u);
      for (int n = 1; n <= 4; ++n)
        EXPECT_TRUE(relatively_near(result.spin_speeds[n - 1], std::pow(n * kPi, 2) * factor, 1e-9))
            << tiny << " m at " << where << ", mode " << n;
    }
  }
}

// The property test of the issue: random rotors (2 to 5 stepped sections, 2 or 3 bearings of
// random stiffness, up to 2 disks), then the same rotors with 1 to 4 random sections of
// 1e-9 .. 1e-2 of the span split off their sections: the first 6 critical speeds agree to 1e-9.
// Seeded, so it is the same test every run; 40 rotors keep it well under a second.
TEST(CriticalSpeedShortSections, RandomTinySectionsDoNotMoveCriticalSpeeds) {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    RotorSpec spec;
    const int pieces = 2 + static_cast<int>(unit(random) * 4.0);
    double span = 0.0;
    for (int i = 0; i < pieces; ++i) {
      spec.pieces.push_back({0.1 + 0.5 * unit(random), 0.03 + 0.05 * unit(random)});
      span += spec.pieces.back().length;
    }
    spec.bearings.push_back({0, std::pow(10.0, 6.0 + 3.0 * unit(random))});
    spec.bearings.push_back(
        {static_cast<std::size_t>(pieces), std::pow(10.0, 6.0 + 3.0 * unit(random))});
    if (unit(random) < 0.3)
      spec.bearings.push_back({static_cast<std::size_t>(1 + unit(random) * (pieces - 1)), 0.0});
    const int disks = static_cast<int>(unit(random) * 3.0);
    for (int d = 0; d < disks; ++d) {
      const double mass = 5.0 + 50.0 * unit(random);
      spec.disks.push_back({static_cast<std::size_t>(unit(random) * (pieces + 1)), mass,
                            mass * 0.01, mass * 0.02 * unit(random)});
    }
    std::sort(spec.bearings.begin(), spec.bearings.end(),
              [](const auto& a, const auto& b) { return a.junction < b.junction; });
    spec.bearings.erase(
        std::unique(spec.bearings.begin(), spec.bearings.end(),
                    [](const auto& a, const auto& b) { return a.junction == b.junction; }),
        spec.bearings.end());
    std::sort(spec.disks.begin(), spec.disks.end(),
              [](const auto& a, const auto& b) { return a.junction < b.junction; });
    spec.disks.erase(
        std::unique(spec.disks.begin(), spec.disks.end(),
                    [](const auto& a, const auto& b) { return a.junction == b.junction; }),
        spec.disks.end());
    const CriticalSpeeds reference = critical_speeds(build(spec), {0.0, 6, {}});
    ASSERT_EQ(reference.status, CriticalSpeedStatus::kOk) << "trial " << trial;
    // Tiny sections: each split off a random piece at a random place, 1e-9 .. 1e-2 of the span.
    std::vector<std::vector<double>> splits(spec.pieces.size());
    const int tiny_count = 1 + static_cast<int>(unit(random) * 4.0);
    for (int t = 0; t < tiny_count; ++t) {
      const std::size_t i = static_cast<std::size_t>(unit(random) * spec.pieces.size());
      const double tiny = span * std::pow(10.0, -9.0 + 7.0 * unit(random)) / spec.pieces[i].length;
      const double at = 0.05 + 0.9 * unit(random) * (1.0 - tiny);
      splits[i].push_back(at);
      splits[i].push_back(at + tiny);
    }
    for (std::vector<double>& s : splits) {
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
    }
    const Rotor split_rotor = build(spec, splits);
    const CriticalSpeeds split = critical_speeds(split_rotor, {0.0, 6, {}});
    // The count itself is a non-decreasing step function of the speed (a count that went down
    // is how a wrong J0 showed while this was written).
    CriticalSpeedSolver solver(split_rotor);
    int previous = 0;
    for (int k = 1; k <= 60; ++k) {
      const int count = solver.count_below(reference.search_limit * k / 60.0);
      EXPECT_GE(count, previous) << "trial " << trial << " at step " << k;
      previous = count;
    }
    EXPECT_EQ(split.status, CriticalSpeedStatus::kOk) << "trial " << trial << ": " << split.note;
    ASSERT_EQ(split.spin_speeds.size(), reference.spin_speeds.size()) << "trial " << trial;
    for (std::size_t n = 0; n < reference.spin_speeds.size(); ++n)
      EXPECT_TRUE(relatively_near(split.spin_speeds[n], reference.spin_speeds[n], 1e-9))
          << "trial " << trial << ", mode " << n + 1;
  }
}

// Many equal sections (the peer comparison's second silent error): a uniform 1.2 m shaft on
// rigid supports cut into 3000, 8190 and 10000 sections gives the pinned-pinned closed form to
// 1e-9 (before: mode 2 -1.8e-4 at 3000, mode 1 +10.4 % at 8190).
TEST(CriticalSpeedShortSections, ThousandsOfEqualSectionsMatchClosedForm) {
  const double factor =
      std::sqrt(kE * circular_second_moment(0.05, 0.0) / (kRho * circular_area(0.05, 0.0)));
  for (int n_sections : {3000, 8190, 10000}) {
    Rotor rotor;
    for (int i = 0; i < n_sections; ++i)
      rotor.sections.push_back(steel_section(1.2 / n_sections, 0.05));
    rotor.bearings = {rigid_bearing(0), rigid_bearing(static_cast<std::size_t>(n_sections))};
    const CriticalSpeeds result = critical_speeds(rotor, {0.0, 3, {}});
    EXPECT_EQ(result.status, CriticalSpeedStatus::kOk);
    ASSERT_EQ(result.spin_speeds.size(), 3u);
    for (int n = 1; n <= 3; ++n)
      EXPECT_TRUE(
          relatively_near(result.spin_speeds[n - 1], std::pow(n * kPi / 1.2, 2) * factor, 1e-9))
          << n_sections << " sections, mode " << n;
  }
}

// A staircase of a linearly tapered shaft (80 -> 40 mm over 1.5 m, midpoint diameters, on
// 5e7 N/m end bearings) converges as the steps are refined, like 1/n^2 (the midpoint rule): the
// differences between 2048, 4096 and 8192 steps shrink by about 4, and the finest is within
// 1e-6 of the Richardson limit (before: 906 rpm at 8192 steps against a converged 837).
TEST(CriticalSpeedShortSections, TaperedStaircaseConverges) {
  auto first_critical = [](int steps) {
    Rotor rotor;
    for (int i = 0; i < steps; ++i) {
      const double z = (i + 0.5) / steps;
      rotor.sections.push_back(steel_section(1.5 / steps, 0.08 - 0.04 * z));
    }
    rotor.bearings = {spring_bearing(0, 5e7), spring_bearing(static_cast<std::size_t>(steps), 5e7)};
    const CriticalSpeeds result = critical_speeds(rotor, {0.0, 1, {}});
    EXPECT_EQ(result.status, CriticalSpeedStatus::kOk);
    return result.spin_speeds.at(0);
  };
  const double a = first_critical(2048), b = first_critical(4096), c = first_critical(8192);
  const double ratio = (a - b) / (b - c);
  EXPECT_NEAR(ratio, 4.0, 0.2);
  const double limit = c + (c - b) / 3.0;
  EXPECT_TRUE(relatively_near(c, limit, 1e-6));
  // And a coarse staircase is already close: 16 steps within 1e-2 (a sanity bound on the limit).
  EXPECT_TRUE(relatively_near(first_critical(16), limit, 1e-2));
}

// What cannot be joined is said: a 1 um section between a disk and a bearing (a bay of its own)
// makes the count's rounding about 1e-4 relative, and the result is marked uncertain, with why.
TEST(CriticalSpeedShortSections, ShortBayBetweenPointEffectsIsUncertain) {
  RotorSpec spec;
  spec.pieces = {{0.5, 0.05}, {1e-6, 0.05}, {0.5, 0.05}};
  spec.bearings = {{0, 1e7}, {2, 1e7}, {3, 1e7}};
  spec.disks = {{1, 10.0, 0.05, 0.08}};
  const CriticalSpeeds result = critical_speeds(build(spec), {0.0, 3, {}});
  EXPECT_EQ(result.status, CriticalSpeedStatus::kUncertain);
  EXPECT_NE(result.note.find("stiffness ratio"), std::string::npos) << result.note;
  EXPECT_EQ(to_string(result.status), "uncertain");
}

}  // namespace
}  // namespace rotor
