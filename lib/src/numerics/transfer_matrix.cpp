#include "rotor/numerics/transfer_matrix.hpp"

#include <cassert>
#include <cmath>

namespace rotor {
namespace {

// Terms of the series in y = x^4 <= 1.5^4 ~ 5.1: the ninth term of S is 5.1^8 / 32! ~ 2e-30.
constexpr int kTerms = 9;

// 1 / n! for n = 0 .. 4 kTerms + 3.
struct InverseFactorials {
  double value[4 * kTerms + 4];
  constexpr InverseFactorials() : value{} {
    double f = 1.0;
    for (int n = 0; n < 4 * kTerms + 4; ++n) {
      if (n > 0) f *= n;
      value[n] = 1.0 / f;
    }
  }
};
constexpr InverseFactorials kInverseFactorial;

// sum_k y^k / (4k + offset)!, by Horner's rule.
double krylov_series(double y, int offset) {
  double sum = 0.0;
  for (int k = kTerms - 1; k >= 0; --k) sum = sum * y + kInverseFactorial.value[4 * k + offset];
  return sum;
}

}  // namespace

Eigen::Matrix4d field_transfer_matrix(double length,
                                      double bending_stiffness,
                                      double mass_per_length,
                                      double whirl_frequency) {
  assert(length > 0.0 && bending_stiffness > 0.0 && mass_per_length >= 0.0);
  const double inertia = mass_per_length * whirl_frequency * whirl_frequency;  // m omega^2
  const double beta = inertia / bending_stiffness;
  const double l = length, l2 = l * l, l3 = l2 * l;
  const double y = beta * l2 * l2;
  assert(y <= kMaxTransferX * kMaxTransferX * kMaxTransferX * kMaxTransferX * (1.0 + 1e-12));
  const double s = krylov_series(y, 0), t = krylov_series(y, 1), u = krylov_series(y, 2),
               v = krylov_series(y, 3);
  const double flexibility = 1.0 / bending_stiffness;
  Eigen::Matrix4d m;
  m << s, l * t, l2 * u * flexibility, l3 * v * flexibility,        //
      beta * l3 * v, s, l * t * flexibility, l2 * u * flexibility,  //
      inertia * l2 * u, inertia * l3 * v, s, l * t,                 //
      inertia * l * t, inertia * l2 * u, beta * l3 * v, s;
  return m;
}

bool chain_stiffness(const Eigen::Matrix4d& t,
                     Eigen::Matrix4d* stiffness,
                     Eigen::Matrix<double, 2, 4>* left_forces,
                     double singular_below) {
  const Eigen::Matrix2d a = t.topLeftCorner<2, 2>(), b = t.topRightCorner<2, 2>();
  const Eigen::Matrix2d c = t.bottomLeftCorner<2, 2>(), d = t.bottomRightCorner<2, 2>();
  const double det = b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0);
  const double size = std::abs(b(0, 0) * b(1, 1)) + std::abs(b(0, 1) * b(1, 0));
  if (!(std::abs(det) > singular_below * size)) return false;
  Eigen::Matrix2d b_inverse;
  b_inverse << b(1, 1), -b(0, 1), -b(1, 0), b(0, 0);
  b_inverse /= det;
  // (M, Q)(0) = g0 (d0; dL) and (M, Q)(L) = gl (d0; dL).
  Eigen::Matrix<double, 2, 4> g0, gl;
  g0.leftCols<2>() = -b_inverse * a;
  g0.rightCols<2>() = b_inverse;
  gl = d * g0;
  gl.leftCols<2>() += c;
  stiffness->row(0) = g0.row(1);   // F1 = Q(0)
  stiffness->row(1) = -g0.row(0);  // M1 = -M(0)
  stiffness->row(2) = -gl.row(1);  // F2 = -Q(L)
  stiffness->row(3) = gl.row(0);   // M2 = M(L)
  if (left_forces) *left_forces = g0;
  return true;
}

}  // namespace rotor
