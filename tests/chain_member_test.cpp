// The joined member of the Wittrick-Williams count (chain_member.hpp): its J0 against the
// clamped-clamped natural frequencies of the same member from an independent finite element
// model written here, and its stiffness against the exact element.
#include "rotor/numerics/chain_member.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "rotor/numerics/element_stiffness.hpp"

namespace rotor {
namespace {

// Clamped-clamped natural frequencies [rad/s] of a chain of uniform pieces by Bernoulli-Euler
// finite elements (Hermite cubics, consistent mass; Przemieniecki 1968, eqs. 5.116 and 11.31),
// `per_piece` elements per piece, ascending.
std::vector<double> clamped_clamped_fe(const std::vector<UniformPiece>& pieces, int per_piece) {
  const int elements = static_cast<int>(pieces.size()) * per_piece;
  const int n = 2 * (elements + 1);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n);
  int e = 0;
  for (const UniformPiece& p : pieces)
    for (int i = 0; i < per_piece; ++i, ++e) {
      const double l = p.length / per_piece, ei = p.bending_stiffness, ra = p.mass_per_length;
      Eigen::Matrix4d ke, me;
      ke << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l,
          6 * l, 2 * l * l, -6 * l, 4 * l * l;
      ke *= ei / (l * l * l);
      me << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156,
          -22 * l, -13 * l, -3 * l * l, -22 * l, 4 * l * l;
      me *= ra * l / 420.0;
      k.block<4, 4>(2 * e, 2 * e) += ke;
      m.block<4, 4>(2 * e, 2 * e) += me;
    }
  const int free = n - 4;  // both ends clamped: drop the first and last two DOFs
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k.block(2, 2, free, free),
                                                                   m.block(2, 2, free, free));
  std::vector<double> omegas;
  for (int i = 0; i < free; ++i) omegas.push_back(std::sqrt(solver.eigenvalues()(i)));
  return omegas;
}

// A heavy, stiff piece between two light, flexible ones: the member's first clamped-clamped
// frequency comes where the pieces' x add up to far less than 4.730 (the uniform beam's first
// root), so J0 must be counted, not assumed zero. J0 steps from 0 to 1 there (checked 0.5 % on
// either side; the FE model of 40 elements per piece is converged to ~1e-7).
TEST(ChainMember, NonUniformMemberCountsItsClampedClampedFrequency) {
  const std::vector<UniformPiece> pieces = {
      {0.2, 1e3, 0.1, 1}, {0.05, 1e7, 200.0, 1}, {0.2, 1e3, 0.1, 1}};
  const double first = clamped_clamped_fe(pieces, 40).front();
  double x_sum = 0.0;
  for (const UniformPiece& p : pieces)
    x_sum += frequency_parameter(p.length, p.bending_stiffness, p.mass_per_length, first);
  ASSERT_LT(x_sum, 1.5);  // the case the count must not assume away
  const ChainMember below = chain_member(pieces, first * 0.995);
  const ChainMember above = chain_member(pieces, first * 1.005);
  ASSERT_TRUE(below.reliable && above.reliable);
  EXPECT_EQ(below.clamped_count, 0);
  EXPECT_EQ(above.clamped_count, 1);
}

// A member of equal pieces is the exact element of the whole length (1e-11: the transfer
// product's rounding), and a uniform member's J0 is that element's.
TEST(ChainMember, EqualPiecesAreTheExactElementOfTheWholeLength) {
  const double ei = 6.4e4, ra = 15.4, omega = 900.0;
  const std::vector<UniformPiece> pieces = {{0.1, ei, ra, 3}, {0.05, ei, ra, 2}};
  const ChainMember member = chain_member(pieces, omega);
  ASSERT_TRUE(member.reliable);
  const Eigen::Matrix4d exact = exact_element_stiffness(0.4, ei, ra, omega);
  EXPECT_LT((member.stiffness - exact).norm(), 1e-11 * exact.norm());
  EXPECT_EQ(member.clamped_count, 0);
}

}  // namespace
}  // namespace rotor
