#include "rotor/numerics/chain_member.hpp"

#include <cassert>
#include <cmath>

#include "rotor/numerics/element_stiffness.hpp"
#include "rotor/numerics/transfer_matrix.hpp"

namespace rotor {
namespace {

// A chain whose transfer block B is singular to within this (relative) is taken to be at a
// clamped-clamped natural frequency: far tighter than the response path's 1e-6, since here the
// caller only moves omega by ~1e-11 .. 1e-8 relative to step off it.
constexpr double kSingularB = 1e-12;

// A 2 x 2 junction block whose determinant is below this, relative to |a c| + b^2, has an
// eigenvalue whose sign rounding can flip.
constexpr double kSingularJunction = 1e-12;

// A single exact element is "on its pole" when 1/cosh x - cos x (= (1 - cos x cosh x) / cosh x,
// the denominator of its frequency functions) is below this: 10 times the band inside which
// exact_element_stiffness shifts x itself, so that J0 and the stiffness are always evaluated at
// the same x.
constexpr double kPoleBand = 1e-10;

// Negative eigenvalues of the symmetric [a b; b c], or -1 when one of them is zero to rounding.
int negative_eigenvalues(double a, double b, double c) {
  const double det = a * c - b * b;
  if (!(std::abs(det) > kSingularJunction * (std::abs(a * c) + b * b))) return -1;
  if (det < 0.0) return 1;
  return a < 0.0 ? 2 : 0;
}

}  // namespace

ChainMember chain_member(std::span<const UniformPiece> pieces, double whirl_frequency) {
  assert(!pieces.empty());
  ChainMember member;
  if (pieces.size() == 1 && pieces[0].copies == 1) {
    const UniformPiece& p = pieces[0];
    member.stiffness =
        exact_element_stiffness(p.length, p.bending_stiffness, p.mass_per_length, whirl_frequency);
    const double x =
        frequency_parameter(p.length, p.bending_stiffness, p.mass_per_length, whirl_frequency);
    member.clamped_count = clamped_clamped_count_below(x);
    member.reliable = !(x >= 1.5 && std::abs(1.0 / std::cosh(x) - std::cos(x)) < kPoleBand);
    return member;
  }
  // A uniform member (one E I and rho A throughout) has the J0 of one element of its whole x,
  // 0 below x = 4.730; only a non-uniform one needs the junctions counted.
  bool uniform = true;
  for (const UniformPiece& p : pieces)
    uniform = uniform && p.bending_stiffness == pieces[0].bending_stiffness &&
              p.mass_per_length == pieces[0].mass_per_length;
  Eigen::Matrix4d chain = Eigen::Matrix4d::Identity();
  bool first = true;
  for (const UniformPiece& p : pieces) {
    assert(p.copies >= 1);
    const Eigen::Matrix4d t =
        field_transfer_matrix(p.length, p.bending_stiffness, p.mass_per_length, whirl_frequency);
    const Eigen::Matrix4d k = uniform ? Eigen::Matrix4d::Zero()
                                      : exact_element_stiffness(p.length, p.bending_stiffness,
                                                                p.mass_per_length, whirl_frequency);
    for (int copy = 0; copy < p.copies; ++copy) {
      if (!first && !uniform) {
        Eigen::Matrix4d partial;
        if (!chain_stiffness(chain, &partial, nullptr, kSingularB)) {
          member.reliable = false;
          return member;
        }
        // The junction block, symmetrized (the chain's stiffness is symmetric to rounding).
        const double a = partial(2, 2) + k(0, 0), c = partial(3, 3) + k(1, 1);
        const double b = 0.5 * (partial(2, 3) + partial(3, 2)) + k(0, 1);
        const int negative = negative_eigenvalues(a, b, c);
        if (negative < 0) {
          member.reliable = false;
          return member;
        }
        member.clamped_count += negative;
      }
      chain = t * chain;
      first = false;
    }
  }
  if (!chain_stiffness(chain, &member.stiffness, nullptr, kSingularB)) member.reliable = false;
  if (uniform) {
    double length = 0.0;
    for (const UniformPiece& p : pieces) length += p.copies * p.length;
    member.clamped_count = clamped_clamped_count_below(frequency_parameter(
        length, pieces[0].bending_stiffness, pieces[0].mass_per_length, whirl_frequency));
  }
  return member;
}

}  // namespace rotor
