// The one-mass model of thesis appendix C (lib/include/rotor/analysis/one_mass_model.hpp):
// appendix C's closed-form magnitudes (C6), (C7) written out here, the same model built as an
// exact distributed rotor (a massless shaft carrying a point mass), and its critical speed
// against the exact model of test case 2.
#include "rotor/analysis/one_mass_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotor/case_results.hpp"
#include "rotor/conventions.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::load_thesis_case;
using rotor::testing::relatively_near;

// cases/thesis/case2-one-mass.toml: W = 49.2 lb, a = 1.27e-3 in, Ks = 22944 lb/in, K = 283300
// lb/in, Omega D = 658000 lb/in, at three speeds below, near and above the critical: (C6), (C7)
// with r = Omega / sqrt(2 Ks g / W), k = K / Ks, eta = Omega D / Ks, in inches, to 1e-12.
TEST(OneMassModel, ReproducesAppendixCClosedForm) {
  const Case c = load_thesis_case("case2-one-mass");
  ASSERT_TRUE(c.one_mass.has_value());
  const double inch = c.units.length;
  const double ws = std::sqrt(2.0 * 22944.0 * 386.4 / 49.2), k = 283300.0 / 22944.0;
  const double eta = 658000.0 / 22944.0, a = 1.27e-3;
  for (double rpm : {3000.0, 5700.0, 12000.0}) {
    const double r2 = std::pow(rpm_to_rad_per_s(rpm) / ws, 2);
    const double d = std::sqrt(std::pow(k - r2 * (1 + k), 2) + eta * eta * std::pow(1 - r2, 2));
    const double x1 = a * r2 * std::sqrt((1 + k) * (1 + k) + eta * eta) / d;  // (C6)
    const double x2 = a * r2 / d;                                             // (C7)
    const OneMassAmplitudes amp = one_mass_amplitudes(*c.one_mass, rpm_to_rad_per_s(rpm));
    EXPECT_TRUE(relatively_near(std::abs(amp.mass) / inch, x1, 1e-12)) << rpm;
    EXPECT_TRUE(relatively_near(std::abs(amp.bearing) / inch, x2, 1e-12)) << rpm;
  }
}

// The one-mass model is the exact method's answer for a rotor built to be it: two massless
// sections of length L/2 with 48 EI / L^3 = 2 Ks, a point mass M at midspan with unbalance M a,
// and the bearings K, D at the ends (the midspan slope is zero by symmetry, so the beam acts as
// the springs Ks). Complex amplitudes agree to 1e-9, forward circles at both stations.
TEST(OneMassModel, EqualsTheExactMethodOnAMasslessShaft) {
  OneMassModel m{12.0, 2e-4, 4.0e6, 3.0e7, 2.0e4, false};
  const double length = 1.0, ei = 2.0 * m.shaft_stiffness * std::pow(length, 3) / 48.0;
  Section s;
  s.length = length / 2;
  s.area = 1e-3;
  s.second_moment = 1e-7;
  s.material = {"massless", ei / s.second_moment, 0.0, 0.0};
  Rotor rotor;
  rotor.sections = {s, s};
  rotor.disks = {{1, m.mass, 0.0, 0.0, false, false, 0.0, 0.0}};
  for (std::size_t node : {0u, 2u}) {
    Bearing b;
    b.node = node;
    b.spin_speeds = {0.0};
    BearingCoefficients row;
    row.stiffness = m.bearing_stiffness * Eigen::Matrix2d::Identity();
    row.damping = m.bearing_damping * Eigen::Matrix2d::Identity();
    b.coefficients = {row};
    rotor.bearings.push_back(b);
  }
  rotor.unbalances = {{1, m.mass * m.eccentricity, 0.0}};
  UnbalanceResponseSolver exact(rotor);
  const UnbalanceResponse r = one_mass_response(m, {300.0, 800.0, 2000.0});
  for (std::size_t k = 0; k < 3; ++k) {
    std::complex<double> x, y;
    exact.node_displacement(r.spin_speeds[k], 1, &x, &y);
    EXPECT_LT(std::abs(r.x_at(k, kOneMassNode) - x), 1e-9 * std::abs(x));
    EXPECT_LT(std::abs(r.y_at(k, kOneMassNode) - y), 1e-9 * std::abs(y));
    exact.node_displacement(r.spin_speeds[k], 0, &x, &y);
    EXPECT_LT(std::abs(r.x_at(k, kOneMassBearingNode) - x), 1e-9 * std::abs(x));
    EXPECT_EQ(r.orbit(k, kOneMassNode).whirl, Whirl::kForward);
  }
}

// Its critical speed (the refined peak of the mass's response, case2-one-mass.toml) is within 1%
// of the exact distributed model's first bending critical speed of test case 2 with the same
// bearings (case2-no-cross-2el: the comparison of thesis Fig. 17; the midspan response peak) and
// of the thesis's quoted 5720 rpm (thesis: one-mass about 5700 rpm).
TEST(OneMassModel, CriticalSpeedWithinOnePercentOfTheExactModel) {
  const CaseResults one_mass = run_case(load_thesis_case("case2-one-mass"));
  ASSERT_EQ(one_mass.peaks.size(), 2u);  // one peak at the mass, one at the bearings
  const double one_mass_rpm = rad_per_s_to_rpm(one_mass.peaks[0].spin_speed);
  Case exact_case = load_thesis_case("case2-no-cross-2el");
  exact_case.stations = {1};
  const CaseResults exact = run_case(exact_case);
  ASSERT_EQ(exact.peaks.size(), 1u);
  const double exact_rpm = rad_per_s_to_rpm(exact.peaks[0].spin_speed);
  EXPECT_TRUE(relatively_near(one_mass_rpm, exact_rpm, 0.01));
  EXPECT_TRUE(relatively_near(one_mass_rpm, 5720.0, 0.01));
  std::cout << "one-mass critical " << one_mass_rpm << " rpm, exact (no cross-coupling) "
            << exact_rpm << " rpm\n";
}

}  // namespace
}  // namespace rotor
