// Whirl ellipses (lib/include/rotor/analysis/orbit.hpp) against closed forms and against the
// thesis's appendix B formulation (A1, A3).
#include "rotor/analysis/orbit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotor/conventions.hpp"

namespace rotor {
namespace {

using C = std::complex<double>;
const C kI(0.0, 1.0);

TEST(Orbit, ForwardCircle) {
  // x = cos, y = sin: travelled from +x toward +y.
  const Orbit o = whirl_orbit(2.0, -2.0 * kI);
  EXPECT_NEAR(o.major, 2.0, 1e-15);
  EXPECT_NEAR(o.minor, 2.0, 1e-15);
  EXPECT_EQ(o.whirl, Whirl::kForward);
}

TEST(Orbit, BackwardCircle) {
  const Orbit o = whirl_orbit(1.0, kI);  // x = cos, y = -sin
  EXPECT_NEAR(o.major, 1.0, 1e-15);
  EXPECT_EQ(o.whirl, Whirl::kBackward);
}

TEST(Orbit, StraightLineAt45Degrees) {
  const Orbit o = whirl_orbit(3.0, 3.0);
  EXPECT_NEAR(o.major, 3.0 * std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(o.minor, 0.0, 1e-14);
  EXPECT_NEAR(o.angle, kPi / 4, 1e-14);
  EXPECT_EQ(o.whirl, Whirl::kPlanar);
}

TEST(Orbit, TiltedForwardEllipse) {
  // An ellipse a = 3, b = 1, major axis at 30 degrees, forward: r(t) = e^{i phi}(a cos t + i b sin
  // t).
  const double a = 3.0, b = 1.0, phi = kPi / 6;
  // x(t) = a cos phi cos t - b sin phi sin t -> X = a cos phi + i b sin phi, etc.
  const C x = a * std::cos(phi) + kI * b * std::sin(phi);
  const C y = a * std::sin(phi) - kI * b * std::cos(phi);
  const Orbit o = whirl_orbit(x, y);
  EXPECT_NEAR(o.major, a, 1e-14);
  EXPECT_NEAR(o.minor, b, 1e-14);
  EXPECT_NEAR(o.angle, phi, 1e-14);
  EXPECT_EQ(o.whirl, Whirl::kForward);
}

TEST(Orbit, MajorAxisAngleIsInZeroToPi) {
  const Orbit o = whirl_orbit(C(-1.0, 0.2), C(2.0, -0.1));
  EXPECT_GE(o.angle, 0.0);
  EXPECT_LT(o.angle, kPi);
}

// Thesis appendix B: A1 = |U|^2 + |V|^2, A3 = 4 (U_R V_I - U_I V_R)^2,
// major = sqrt((A1 + sqrt(A1^2 - A3)) / 2), minor = sqrt((A1 - sqrt(A1^2 - A3)) / 2).
TEST(Orbit, AgreesWithAppendixBFormulas) {
  for (const auto& [x, y] :
       {std::pair{C(1.0, 0.3), C(-0.2, 0.7)}, std::pair{C(0.01, -2.0), C(1.5, 0.4)},
        std::pair{C(5e-4, 1e-4), C(-2e-4, 3e-4)}}) {
    const double a1 = std::norm(x) + std::norm(y);
    const double a3 = 4.0 * std::pow(x.real() * y.imag() - x.imag() * y.real(), 2);
    const double root = std::sqrt(a1 * a1 - a3);
    const Orbit o = whirl_orbit(x, y);
    EXPECT_NEAR(o.major, std::sqrt((a1 + root) / 2), 1e-12 * o.major);
    EXPECT_NEAR(o.minor, std::sqrt((a1 - root) / 2), 1e-9 * o.major);
    // The position at the major-axis angle really is at distance `major` from the centre.
    double best = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double t = 2 * kPi * k / 20000;
      const double u = (x * std::exp(kI * t)).real(), v = (y * std::exp(kI * t)).real();
      best = std::max(best, std::hypot(u, v));
    }
    EXPECT_NEAR(o.major, best, 1e-6 * o.major);
  }
}

}  // namespace
}  // namespace rotor
