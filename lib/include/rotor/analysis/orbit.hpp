#pragma once
#include <complex>

#include "rotor/analysis/whirl.hpp"

namespace rotor {

// The whirl ellipse traced by a node whose displacements are u(t) = Re(X e^{i omega t}),
// v(t) = Re(Y e^{i omega t}) (thesis appendix B). Splitting the orbit r = u + i v into a forward
// and a backward circle, r = R_f e^{i omega t} + R_b e^{-i omega t} with
//   R_f = (X + i Y) / 2,   R_b = (conj X + i conj Y) / 2,
// gives major = |R_f| + |R_b|, minor = | |R_f| - |R_b| |, and the major axis at the angle
// (arg R_f + arg R_b) / 2 from +x. Appendix B's A1/A3 form is the same thing squared
// (tests/orbit_test.cpp checks both); its ATAN (not ATAN2) fixes the angle only modulo 90 deg.
struct Orbit {
  double major = 0.0;  // major semi-axis [length unit of X, Y]
  double minor = 0.0;  // minor semi-axis, >= 0
  double angle = 0.0;  // angle of the major axis from +x toward +y [rad], in [0, pi)
  // +1 forward (travelled from +x toward +y, with the spin), -1 backward, 0 when the orbit
  // degenerates to a line or a point (|R_f| = |R_b| to 1e-12 of the major semi-axis).
  Whirl whirl = Whirl::kPlanar;
};

Orbit whirl_orbit(std::complex<double> x, std::complex<double> y);

}  // namespace rotor
