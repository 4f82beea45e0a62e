#pragma once
#include <Eigen/Core>

namespace rotor {

// Exact dynamic stiffness of a uniform Bernoulli-Euler beam element in one plane, DOFs
// (w1, w1', w2, w2') with end forces (F1, M1, F2, M2) work-conjugate to them, for harmonic motion
// at whirl frequency omega [rad/s] (thesis section 4.2, eqs. 24-32; McCallion, Bishop's
// frequency functions). With lambda^4 = rho A omega^2 / (E I), x = lambda L, c = cos x, s = sin x,
// C = cosh x, S = sinh x and Delta = 1 - c C, solving E I w'''' = rho A omega^2 w exactly gives
//
//              [  Fa   Fb  -Fc   Fd ]      Fa = lambda^3 (c S + s C) / Delta
//   K = E I *  [  Fb   Fe  -Fd   Ff ]      Fb = lambda^2  s S        / Delta
//              [ -Fc  -Fd   Fa  -Fb ]      Fc = lambda^3 (s + S)     / Delta
//              [  Fd   Ff  -Fb   Fe ]      Fd = lambda^2 (C - c)     / Delta
//                                          Fe = lambda   (s C - c S) / Delta
//                                          Ff = lambda   (S - s)     / Delta
//
// At omega -> 0 it tends to the static matrix (12, 6L, 4L^2, 2L^2) E I / L^3. Evaluation:
// - small x (< 1.5): each frequency function is written as x^k p(x^4) with p a power series
//   (the leading terms cancel analytically, so 1 - cos x cosh x loses nothing at small x);
// - otherwise numerator and denominator are divided by cosh x, so x up to 1e3 cannot overflow.
// Poles: at the clamped-clamped natural frequencies of the element (Delta = 0, x = 4.7300,
// 7.8532, ...) the matrix is infinite. The nodal response stays finite and continuous there, so
// within a relative 1e-11 of a pole x is moved off it by a relative 1e-9 (the result is then the
// limit to about that accuracy) instead of returning infinities.
Eigen::Matrix4d exact_element_stiffness(double length,             // L [m]
                                        double bending_stiffness,  // E I [N m^2]
                                        double mass_per_length,    // rho A [kg/m]
                                        double whirl_frequency);   // omega [rad/s]

// The static (omega = 0) stiffness matrix of the same element, closed form.
Eigen::Matrix4d static_element_stiffness(double length, double bending_stiffness);

// x = lambda L = L (rho A omega^2 / E I)^(1/4), the element's frequency parameter.
double frequency_parameter(double length,
                           double bending_stiffness,
                           double mass_per_length,
                           double whirl_frequency);

// Number of natural frequencies of the element with both ends clamped that lie strictly below
// the frequency parameter x, i.e. roots of cos x cosh x = 1 in (0, x): the J0 term of the
// Wittrick-Williams count (Williams & Wittrick 1970): J0 = i - (1 - (-1)^i sgn(1 - c C)) / 2,
// i = floor(x / pi). x above 1e6 pi counts as 1e6 pi (about a million modes; no real element
// comes near it), so the count always fits an int.
int clamped_clamped_count_below(double x);

}  // namespace rotor
