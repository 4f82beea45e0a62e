// Eigenanalysis of the finite element model (lib/include/rotor/analysis/eigen_analysis.hpp)
// against closed forms written here: pinned-pinned Bernoulli-Euler and Timoshenko beams, the
// frequency equation of a uniform beam on end springs (thesis test cases 1 and 2), a damped
// Jeffcott rotor's log decrement and a gyroscopic disk's forward/backward split.
#include "rotor/analysis/eigen_analysis.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>

#include "rotor/conventions.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::load_thesis_case;
using rotor::testing::relatively_near;

// A uniform shaft of `sections` equal sections on rigid (pinned) ends, SI.
Rotor pinned_shaft(double length, double diameter, int sections) {
  Section s;
  s.length = length / sections;
  s.outer_diameter = diameter;
  s.area = circular_area(diameter, 0.0);
  s.second_moment = circular_second_moment(diameter, 0.0);
  s.material = {"steel", 2.1e11, 7850.0, 2.1e11 / 2.6};
  Rotor rotor;
  rotor.sections.assign(sections, s);
  Bearing left, right;
  left.rigid = right.rigid = true;
  right.node = static_cast<std::size_t>(sections);
  rotor.bearings = {left, right};
  return rotor;
}

// Distinct values of an ascending list (x/y pairs of an isotropic rotor are one critical speed).
std::vector<double> distinct(std::vector<double> v, double tolerance = 1e-7) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x > out.back() * (1.0 + tolerance)) out.push_back(x);
  return out;
}

std::vector<double> natural_frequencies(const Rotor& rotor, FeOptions options, double spin_speed) {
  const FeAssembler assembler(rotor, options);
  const DampedModes modes = damped_modes(assembler, spin_speed);
  EXPECT_EQ(modes.status, EigenStatus::kOk);
  std::vector<double> w;
  for (const DampedMode& m : modes.modes) w.push_back(m.whirl_frequency);
  return distinct(w);
}

// Undamped, non-rotating, pinned-pinned uniform shaft: the FE frequencies tend to
// (n pi / L)^2 sqrt(EI / rho A) from above (consistent mass is an upper bound, Rayleigh-Ritz) at
// the rate h^4: with 40 elements the first three are within 1e-5 (mode 3's error is ~2e-6 there:
// (3 pi h / L)^4 / 720 scaled); the observed order between
// 5 and 10 elements lies in [3.5, 4.5].
TEST(EigenAnalysis, PinnedPinnedShaftConvergesToClosedForm) {
  const double length = 1.2, diameter = 0.05;
  const double ei = 2.1e11 * circular_second_moment(diameter, 0.0);
  const double rho_a = 7850.0 * circular_area(diameter, 0.0);
  auto exact = [&](int n) { return std::pow(n * kPi / length, 2) * std::sqrt(ei / rho_a); };
  const Rotor rotor = pinned_shaft(length, diameter, 1);
  const std::vector<double> w5 = natural_frequencies(rotor, {5, BeamTheory::kEulerBernoulli}, 0.0);
  const std::vector<double> w10 =
      natural_frequencies(rotor, {10, BeamTheory::kEulerBernoulli}, 0.0);
  const std::vector<double> w40 =
      natural_frequencies(rotor, {40, BeamTheory::kEulerBernoulli}, 0.0);
  for (int n = 1; n <= 3; ++n) {
    EXPECT_TRUE(relatively_near(w40[n - 1], exact(n), 1e-5)) << "mode " << n;
    const double e5 = w5[n - 1] / exact(n) - 1, e10 = w10[n - 1] / exact(n) - 1;
    EXPECT_GT(e10, 0.0) << "from above, mode " << n;
    const double order = std::log2(e5 / e10);
    EXPECT_GT(order, 3.5) << "mode " << n;
    EXPECT_LT(order, 4.5) << "mode " << n;
  }
}

// Natural frequencies [rad/s] of a free uniform Bernoulli-Euler beam on two identical end springs
// k (no moment restraint), from its exact frequency equation, found by scanning and bisection:
// w = A cos bz + B sin bz + C cosh bz + D sinh bz, b^4 = rho A w^2 / EI, with
//   w''(0) = 0, EI w'''(0) + k w(0) = 0, w''(L) = 0, -EI w'''(L) + k w(L) = 0.
std::vector<double> beam_on_springs(double length, double ei, double rho_a, double k, int count) {
  auto determinant = [&](double w) {
    const double b = std::pow(rho_a * w * w / ei, 0.25), x = b * length;
    const double c = std::cos(x), s = std::sin(x), ch = std::cosh(x), sh = std::sinh(x);
    const double e = ei * b * b * b;
    Eigen::Matrix4d m;
    m << -1, 0, 1, 0,  //
        k, -e, k, e,   //
        -c / ch, -s / ch, 1, sh / ch, (-e * s + k * c) / ch, (e * c + k * s) / ch,
        (-e * sh + k * ch) / ch, (-e * ch + k * sh) / ch;
    m.row(1) /= std::max(k, e);
    m.row(3) /= std::max(k, e);
    return m.determinant();
  };
  std::vector<double> roots;
  double w0 = 1e-3, f0 = determinant(w0);
  for (double w1 = w0 * 1.001; roots.size() < static_cast<std::size_t>(count); w1 *= 1.001) {
    const double f1 = determinant(w1);
    if ((f0 > 0) != (f1 > 0)) {
      double a = w0, b = w1, fa = f0;
      for (int i = 0; i < 200 && b - a > 1e-14 * b; ++i) {
        const double mid = 0.5 * (a + b), fm = determinant(mid);
        if ((fm > 0) == (fa > 0))
          a = mid, fa = fm;
        else
          b = mid;
      }
      roots.push_back(0.5 * (a + b));
    }
    w0 = w1, f0 = f1;
  }
  return roots;
}

// FE critical speeds -> exact, thesis test cases 1 and 2 (uniform shafts on end springs, no
// damping; case 2 without cross-coupling: its x and y planes are independent beams on kxx and
// kyy). The first three distinct critical speeds with 8 elements per section are within 0.1% of
// the exact frequency equation's roots (in fact within 1e-4), and the error falls like h^4
// between 2 and 4 elements per section (observed order in [3.5, 4.5]).
TEST(EigenAnalysis, CriticalSpeedsConvergeToTheExactSolution) {
  for (const char* name :
       {"case1-b-k1e3", "case1-b-k1e5", "case1-b-k1e6", "case1-b-k1e8", "case2-no-cross-2el"}) {
    const Case c = load_thesis_case(name);
    const Section& s = c.rotor.sections.front();
    const double length = c.rotor.length(), ei = s.bending_stiffness(), rho_a = s.mass_per_length();
    std::vector<double> exact;
    for (int plane = 0; plane < 2; ++plane) {
      const double k = c.rotor.bearings.front().coefficients.front().stiffness(plane, plane);
      for (double w : beam_on_springs(length, ei, rho_a, k, 3)) exact.push_back(w);
    }
    exact = distinct(exact);
    auto fe = [&](int per_section) {
      std::vector<double> w;
      const FeAssembler assembler(c.rotor, {per_section, BeamTheory::kEulerBernoulli});
      for (const FeCriticalSpeed& cs : fe_critical_speeds(assembler, 12).speeds)
        w.push_back(cs.spin_speed);
      return distinct(w);
    };
    const std::vector<double> f2 = fe(2), f4 = fe(4), f8 = fe(8);
    for (int n = 0; n < 3; ++n) {
      EXPECT_TRUE(relatively_near(f8[n], exact[n], 1e-3)) << name << " mode " << n + 1;
      const double order = std::log2((f2[n] / exact[n] - 1) / (f4[n] / exact[n] - 1));
      std::cout << name << " mode " << n + 1 << ": exact " << rad_per_s_to_rpm(exact[n])
                << " rpm, FE 8/section " << rad_per_s_to_rpm(f8[n]) << " rpm, error "
                << f8[n] / exact[n] - 1 << ", order(2->4) " << order << "\n";
      EXPECT_GT(order, 3.5) << name << " mode " << n + 1;
      EXPECT_LT(order, 4.5) << name << " mode " << n + 1;
    }
  }
}

// A Jeffcott rotor: a point mass m at midspan of a nearly massless shaft (rho A L = 1e-6 m) on
// rigid ends, with an isotropic damper c to ground at the mass. Its lateral modes obey
// m z'' + c z' + k z = 0, k = 48 EI / L^3, so zeta = c / (2 sqrt(k m)) and the log decrement is
// 2 pi zeta / sqrt(1 - zeta^2), whatever the spin speed (a point mass has no gyroscopic term).
// Tolerance 1e-5: the shaft's own mass, 1e-6 of the disk's, and its rotary inertia.
struct Jeffcott {
  static constexpr double kLength = 0.6, kDiameter = 0.02, kMass = 10.0;
  Rotor rotor;
  double stiffness = 0.0;
  explicit Jeffcott(double damping) {
    rotor = pinned_shaft(kLength, kDiameter, 2);
    for (Section& s : rotor.sections) s.material.density = 1e-6 * kMass / (s.area * kLength);
    rotor.disks = {{1, kMass, 0.0, 0.0, false, false, 0.0, 0.0}};
    Bearing damper;
    damper.node = 1;
    damper.spin_speeds = {0.0};
    BearingCoefficients row;
    row.damping = damping * Eigen::Matrix2d::Identity();
    damper.coefficients = {row};
    rotor.bearings.push_back(damper);
    stiffness = 48.0 * rotor.sections[0].bending_stiffness() / std::pow(kLength, 3);
  }
};

TEST(EigenAnalysis, JeffcottRotorHasTheAnalyticLogDecrement) {
  for (double zeta : {0.01, 0.1, 0.3}) {
    Jeffcott j(0.0);
    const double c = 2.0 * zeta * std::sqrt(j.stiffness * Jeffcott::kMass);
    j = Jeffcott(c);
    const double delta = 2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta);
    const double wd = std::sqrt(j.stiffness / Jeffcott::kMass) * std::sqrt(1.0 - zeta * zeta);
    const FeAssembler assembler(j.rotor, {});
    for (double spin : {0.0, 500.0}) {
      const DampedModes modes = damped_modes(assembler, spin, 2);
      ASSERT_EQ(modes.modes.size(), 2u);
      for (const DampedMode& m : modes.modes) {
        EXPECT_TRUE(relatively_near(m.log_decrement, delta, 1e-5)) << "zeta " << zeta;
        EXPECT_TRUE(relatively_near(m.damping_ratio, zeta, 1e-5)) << "zeta " << zeta;
        EXPECT_TRUE(relatively_near(m.whirl_frequency, wd, 1e-5)) << "zeta " << zeta;
        EXPECT_FALSE(m.unstable());
      }
    }
  }
}

// A gyroscopic disk at midspan of the nearly massless pinned shaft: its tilt z = theta + i psi
// obeys I_T z'' - i I_P Omega z' + k_t z = 0 (disk.hpp), k_t = 12 EI / L (the moment stiffness
// of a pinned-pinned span at midspan), so the forward mode whirls at
//   omega_f = (I_P Omega + sqrt(I_P^2 Omega^2 + 4 I_T k_t)) / (2 I_T)
// and the backward at omega_b = omega_f - I_P Omega / I_T. The eigenvectors' circle split must
// call the higher one forward. Tolerance 1e-4 (the shaft's mass, 1e-6 of the disk's).
TEST(EigenAnalysis, GyroscopicDiskSplitsIntoForwardAndBackwardWhirl) {
  Jeffcott j(0.0);
  const double it = 0.05, ip = 0.09;
  j.rotor.disks = {{1, Jeffcott::kMass, it, ip, true, true, 0.0, 0.0}};
  j.rotor.bearings.pop_back();
  const double kt = 12.0 * j.rotor.sections[0].bending_stiffness() / Jeffcott::kLength;
  const double spin = 400.0;
  const double wf = (ip * spin + std::sqrt(ip * ip * spin * spin + 4.0 * it * kt)) / (2.0 * it);
  const double wb = wf - ip * spin / it;
  const FeAssembler assembler(j.rotor, {});
  const DampedModes modes = damped_modes(assembler, spin);
  const DampedMode* forward = nullptr;
  const DampedMode* backward = nullptr;
  for (const DampedMode& m : modes.modes) {
    if (std::abs(m.whirl_frequency / wf - 1) < 1e-3) forward = &m;
    if (std::abs(m.whirl_frequency / wb - 1) < 1e-3) backward = &m;
  }
  ASSERT_NE(forward, nullptr);
  ASSERT_NE(backward, nullptr);
  EXPECT_TRUE(relatively_near(forward->whirl_frequency, wf, 1e-4));
  EXPECT_TRUE(relatively_near(backward->whirl_frequency, wb, 1e-4));
  EXPECT_EQ(forward->whirl, Whirl::kForward);
  EXPECT_EQ(backward->whirl, Whirl::kBackward);
}

// Timoshenko, stubby pinned-pinned shaft (L/D = 2): shear and rotary inertia lower the
// frequencies below Bernoulli-Euler by what the simply supported Timoshenko beam's frequency
// equation gives. With w = W sin(k z), phi = P cos(k z), k = n pi / L, the Timoshenko equations
//   kappa G A (w'' - phi') = rho A w_tt,   E I phi'' + kappa G A (w' - phi) = rho I phi_tt
// give (kappa G A k)^2 = (rho A w^2 - kappa G A k^2)(rho I w^2 - E I k^2 - kappa G A),
// a quadratic in w^2 whose lower root is mode n's frequency. kappa is Cowper's (as the element).
// (The FE spectrum also holds the pure-shear mode w = 0, phi = const at sqrt(kappa G A / rho I),
// which lies between modes 2 and 3 here; modes are matched to the nearest FE frequency.)
// Tolerances: the Timoshenko element converges at O(h^2) (fe_beam_element.hpp), measured here as
// an observed order in [1.8, 2.2] between 40 and 80 elements; its Richardson extrapolation
// (4 w80 - w40) / 3 then matches the closed form to 2e-5, and the FE shift w_T / w_EB at 80
// elements matches the closed-form ratio to 5e-4 (the O(h^2) error left there is 1e-5, 2e-4 and
// 4e-4 for modes 1-3). The shift itself is 4-57%, so none of this can pass by accident.
TEST(EigenAnalysis, TimoshenkoStubbyShaftMatchesTheClosedForm) {
  const double diameter = 0.1, length = 2.0 * diameter;
  const Rotor rotor = pinned_shaft(length, diameter, 1);
  const Section& s = rotor.sections[0];
  const double e = s.material.youngs_modulus, g = s.material.shear_modulus;
  const double kappa = circular_shear_coefficient(diameter, 0.0, e / (2.0 * g) - 1.0);
  const double rho = s.material.density, a = s.area, i = s.second_moment;
  auto timoshenko = [&](int n) {
    const double k = n * kPi / length, kga = kappa * g * a;
    // (rho A x - kGA k^2)(rho I x - EI k^2 - kGA) - (kGA k)^2 = 0, x = w^2.
    const double qa = rho * a * rho * i;
    const double qb = -(rho * a * (e * i * k * k + kga) + rho * i * kga * k * k);
    const double qc = kga * k * k * (e * i * k * k + kga) - kga * kga * k * k;
    return std::sqrt((-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa));
  };
  auto euler = [&](int n) { return std::pow(n * kPi / length, 2) * std::sqrt(e * i / (rho * a)); };
  auto nearest = [](const std::vector<double>& w, double target) {
    return *std::min_element(w.begin(), w.end(), [&](double x, double y) {
      return std::abs(x - target) < std::abs(y - target);
    });
  };
  // Non-rotating and undamped, the modes solve K q = w^2 M q: the assembled matrices go to a
  // symmetric generalized solver (much faster than the state-space solve at 320 DOFs).
  auto frequencies = [&](int elements, BeamTheory beam) {
    const FeSystemMatrices m = FeAssembler(rotor, {elements, beam}).system_matrices(0.0);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(m.stiffness, m.mass);
    std::vector<double> w;
    for (double x : solver.eigenvalues()) w.push_back(std::sqrt(x));
    return distinct(w);
  };
  const std::vector<double> t40 = frequencies(40, BeamTheory::kTimoshenko);
  const std::vector<double> t80 = frequencies(80, BeamTheory::kTimoshenko);
  const std::vector<double> b80 = frequencies(80, BeamTheory::kEulerBernoulli);
  for (int n = 1; n <= 3; ++n) {
    const double exact = timoshenko(n);
    const double w40 = nearest(t40, exact), w80 = nearest(t80, exact);
    const double order = std::log2((w40 - exact) / (w80 - exact));
    EXPECT_GT(order, 1.8) << "mode " << n;
    EXPECT_LT(order, 2.2) << "mode " << n;
    EXPECT_TRUE(relatively_near((4.0 * w80 - w40) / 3.0, exact, 2e-5)) << "mode " << n;
    const double ratio = w80 / nearest(b80, euler(n));
    EXPECT_TRUE(relatively_near(ratio, exact / euler(n), 5e-4)) << "mode " << n;
    EXPECT_LT(ratio, 0.97) << "a stubby shaft: a large shift, mode " << n;
  }
}

// The damped modes of an undamped rotor are not flagged unstable by rounding (thesis test case 1,
// 16 elements: real parts of rounding size only).
TEST(EigenAnalysis, UndampedRotorIsNotFlaggedUnstable) {
  const Case c = load_thesis_case("case1-b-k1e8");
  const FeAssembler assembler(c.rotor, {8, BeamTheory::kEulerBernoulli});
  const DampedModes modes = damped_modes(assembler, rpm_to_rad_per_s(3000.0));
  ASSERT_GT(modes.modes.size(), 20u);
  for (const DampedMode& m : modes.modes) EXPECT_FALSE(m.unstable()) << m.log_decrement;
}

}  // namespace
}  // namespace rotor
