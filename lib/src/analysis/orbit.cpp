#include "rotor/analysis/orbit.hpp"

#include <cmath>

#include "rotor/conventions.hpp"

namespace rotor {

Orbit whirl_orbit(std::complex<double> x, std::complex<double> y) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> forward = (x + i * y) / 2.0;
  const std::complex<double> backward = (std::conj(x) + i * std::conj(y)) / 2.0;
  const double f = std::abs(forward), b = std::abs(backward);
  Orbit orbit;
  orbit.major = f + b;
  orbit.minor = std::abs(f - b);
  if (orbit.major == 0.0) return orbit;
  // Where the two circles line up: omega t = (arg R_b - arg R_f) / 2, direction (sum) / 2.
  // A circle (b = 0) has no major axis; its angle is that of the t = 0 position.
  double angle = b > 0.0 && f > 0.0 ? 0.5 * (std::arg(forward) + std::arg(backward))
                 : f > 0.0          ? std::arg(forward)
                                    : std::arg(backward);
  angle = std::fmod(angle, kPi);
  if (angle < 0.0) angle += kPi;
  if (angle >= kPi) angle -= kPi;
  orbit.angle = angle;
  const double tolerance = 1e-12 * orbit.major;
  orbit.whirl = f - b > tolerance   ? Whirl::kForward
                : b - f > tolerance ? Whirl::kBackward
                                    : Whirl::kPlanar;
  return orbit;
}

}  // namespace rotor
