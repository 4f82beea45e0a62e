// Field transfer matrices and chain stiffness (lib/include/rotor/numerics/transfer_matrix.hpp)
// against the exact element (element_stiffness.hpp, an independent closed form in other
// functions) and the static beam.
#include "rotor/numerics/transfer_matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "rotor/numerics/element_stiffness.hpp"

namespace rotor {
namespace {

constexpr double kEi = 2.1e11 * 3.07e-7, kRhoA = 7850.0 * 1.963e-3;  // 50 mm steel shaft

// Whirl frequency [rad/s] at which length L has frequency parameter x.
double omega_for(double x, double length) {
  return std::pow(x / length, 2) * std::sqrt(kEi / kRhoA);
}

// Largest entry difference, each entry relative to its own row's and column's scale
// (k(i,i) k(j,j))^(1/2): stiffness entries mix N/m, N and N m.
double scaled_difference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double scale = std::sqrt(std::abs(b(i, i) * b(j, j)));
      worst = std::max(worst, std::abs(a(i, j) - b(i, j)) / scale);
    }
  return worst;
}

// At omega = 0 the transfer matrix is the static one: w = w0 + L w0' + L^2 M0 / 2EI +
// L^3 Q0 / 6EI, w' = w0' + L M0 / EI + L^2 Q0 / 2EI, M = M0 + L Q0, Q = Q0 (exact in floating
// point up to the division: 1e-15).
TEST(TransferMatrix, StaticLimitIsTheCantileverRelations) {
  const double l = 0.3;
  const Eigen::Matrix4d t = field_transfer_matrix(l, kEi, kRhoA, 0.0);
  Eigen::Matrix4d expected;
  expected << 1, l, l * l / (2 * kEi), l * l * l / (6 * kEi),  //
      0, 1, l / kEi, l * l / (2 * kEi),                        //
      0, 0, 1, l,                                              //
      0, 0, 0, 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(t(i, j), expected(i, j), 1e-15 * std::abs(expected(i, j)) + 0.0) << i << j;
}

// One element: the chain stiffness from its transfer matrix is the exact dynamic stiffness,
// evaluated by different functions (the exact element's frequency functions by series below
// x = 1.5), to 1e-12 of the matrix scale; and it is symmetric (a conservative element).
TEST(TransferMatrix, OneElementChainIsTheExactElement) {
  const double l = 0.4;
  for (double x : {1e-4, 0.05, 0.4, 1.0, 1.5}) {
    const double w = omega_for(x, l);
    Eigen::Matrix4d k;
    ASSERT_TRUE(chain_stiffness(field_transfer_matrix(l, kEi, kRhoA, w), &k)) << x;
    const Eigen::Matrix4d exact = exact_element_stiffness(l, kEi, kRhoA, w);
    EXPECT_LT(scaled_difference(k, exact), 1e-12) << "x = " << x;
    EXPECT_LT(scaled_difference(k, k.transpose()), 1e-12) << "x = " << x;
  }
}

// A chain of n equal elements (product of n transfer matrices) is the exact element of the whole
// length, for x of the whole chain up to 1.5 and n up to 10^4. 1e-11: the product's rounding
// grows like n eps (an assembled, condensed chain of stiffness matrices would lose eps n^4).
TEST(TransferMatrix, ChainOfElementsIsTheExactElementOfTheWholeLength) {
  const double total = 1.2;
  for (int n : {2, 7, 100, 10000}) {
    for (double x : {0.01, 0.8, 1.5}) {
      const double w = omega_for(x, total);
      const Eigen::Matrix4d one = field_transfer_matrix(total / n, kEi, kRhoA, w);
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      for (int e = 0; e < n; ++e) t = one * t;
      Eigen::Matrix4d k;
      ASSERT_TRUE(chain_stiffness(t, &k));
      EXPECT_LT(scaled_difference(k, exact_element_stiffness(total, kEi, kRhoA, w)), 1e-11)
          << n << " elements, x = " << x;
    }
  }
}

// Two different sections in a chain: the stiffness condensed from the transfer product equals
// the static condensation (Schur complement) of the two assembled exact elements onto the chain
// ends, to 1e-12 (two elements: no conditioning to speak of).
TEST(TransferMatrix, StepInSectionEqualsCondensedAssembly) {
  const double l1 = 0.3, l2 = 0.5, ei2 = 3.0 * kEi, rho_a2 = 1.7 * kRhoA;
  const double w = omega_for(0.6, l1);
  const Eigen::Matrix4d t =
      field_transfer_matrix(l2, ei2, rho_a2, w) * field_transfer_matrix(l1, kEi, kRhoA, w);
  Eigen::Matrix4d k;
  ASSERT_TRUE(chain_stiffness(t, &k));
  Eigen::Matrix<double, 6, 6> assembled = Eigen::Matrix<double, 6, 6>::Zero();
  assembled.topLeftCorner<4, 4>() += exact_element_stiffness(l1, kEi, kRhoA, w);
  assembled.bottomRightCorner<4, 4>() += exact_element_stiffness(l2, ei2, rho_a2, w);
  // Ends: DOFs 0, 1 (left) and 4, 5 (right); interior 2, 3.
  const int ends[4] = {0, 1, 4, 5}, inner[2] = {2, 3};
  Eigen::Matrix4d kbb;
  Eigen::Matrix<double, 4, 2> kbi;
  Eigen::Matrix2d kii;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) kbb(i, j) = assembled(ends[i], ends[j]);
    for (int j = 0; j < 2; ++j) kbi(i, j) = assembled(ends[i], inner[j]);
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) kii(i, j) = assembled(inner[i], inner[j]);
  const Eigen::Matrix4d condensed = kbb - kbi * kii.inverse() * kbi.transpose();
  EXPECT_LT(scaled_difference(k, condensed), 1e-12);
}

// At the first clamped-clamped natural frequency of the chain (x = 4.7300 for a uniform one,
// beyond the transfer matrices' range: a chain of four elements of x = 1.1825 each) the stiffness
// is unbounded and chain_stiffness says so.
TEST(TransferMatrix, ClampedClampedNaturalFrequencyIsReported) {
  const double x = 4.730040744862704, l = 1.0;
  const double w = omega_for(x, l);
  const Eigen::Matrix4d one = field_transfer_matrix(l / 4, kEi, kRhoA, w);
  Eigen::Matrix4d k;
  EXPECT_FALSE(chain_stiffness(one * one * one * one, &k));
}

}  // namespace
}  // namespace rotor
