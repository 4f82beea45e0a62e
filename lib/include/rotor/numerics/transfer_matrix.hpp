#pragma once
#include <Eigen/Core>

namespace rotor {

// The field transfer matrix of a uniform Bernoulli-Euler beam in harmonic motion at whirl
// frequency omega [rad/s], in one plane: the state s = (w, w', M, Q) with M = E I w'' and
// Q = E I w''' (continuous across a junction that carries no point effect) at the element's right
// end is T s(left end). From the exact solution of E I w'''' = rho A omega^2 w in Krylov-Duncan
// functions (Pilkey, Formulas for Stress, Strain and Structural Matrices, 2nd ed., Table 11-22;
// the thesis's eqs. 24-32 in another basis), with beta = rho A omega^2 / (E I), x = beta^(1/4) L
// and the series S = sum y^k / (4k)!, T = sum y^k / (4k+1)!, U = sum y^k / (4k+2)!,
// V = sum y^k / (4k+3)!, y = x^4:
//
//         [ S              L T            L^2 U / EI     L^3 V / EI ]
//   T  =  [ beta L^3 V     S              L T / EI       L^2 U / EI ]
//         [ m w^2 L^2 U    m w^2 L^3 V    S              L T        ]      m = rho A, w = omega
//         [ m w^2 L T      m w^2 L^2 U    beta L^3 V     S          ]
//
// Every entry is >= 0, so products of transfer matrices (a chain of elements) involve no
// cancellation: unlike an assembled stiffness matrix, whose entries grow as E I / L^3 and whose
// condition number grows as n^4 with the number of elements n, a chain's transfer matrix is
// accurate to about n eps. Its entries grow as cosh x, so it is used only for x <= kMaxTransferX
// (there cosh x < 2.4 and the series below need at most 9 terms).
//
// x = (rho A omega^2 / E I)^(1/4) L must be <= kMaxTransferX.
inline constexpr double kMaxTransferX = 1.5;

Eigen::Matrix4d field_transfer_matrix(double length,             // L [m]
                                      double bending_stiffness,  // E I [N m^2]
                                      double mass_per_length,    // rho A [kg/m]
                                      double whirl_frequency);   // omega [rad/s]

// The dynamic stiffness of a chain of elements from its transfer matrix `t` (the product of the
// elements' field transfer matrices, right to left), in the DOFs and sign convention of
// exact_element_stiffness (element_stiffness.hpp): (w1, w1', w2, w2') -> (F1, M1, F2, M2), where
// F1 = Q(0), M1 = -M(0), F2 = -Q(L), M2 = M(L) (integration by parts of the virtual work
// E I w'' dw''). With t = [A B; C D] in 2 x 2 blocks, the end moments and shears are
//   (M, Q)(0) = B^-1 (d(L) - A d(0)),   (M, Q)(L) = C d(0) + D (M, Q)(0),   d = (w, w').
// Returns false, leaving `stiffness` unset, when B is singular to within `singular_below`
// (|det B| relative to |b00 b11| + |b01 b10|): the chain is at (or near) a natural frequency with
// both ends clamped, where its stiffness is infinite. `left_forces`, if given, receives the 2 x 4
// map from (d(0), d(L)) to (M, Q)(0), with which the state anywhere inside the chain follows from
// its end displacements.
bool chain_stiffness(const Eigen::Matrix4d& t,
                     Eigen::Matrix4d* stiffness,
                     Eigen::Matrix<double, 2, 4>* left_forces = nullptr,
                     double singular_below = 1e-6);

}  // namespace rotor
