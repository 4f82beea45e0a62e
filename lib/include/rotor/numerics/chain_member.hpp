#pragma once
#include <Eigen/Core>
#include <span>

namespace rotor {

// `copies` equal consecutive uniform pieces of a shaft, each of length `length`, as one link of a
// chain (chain_member below). Every piece must have x = lambda L <= kMaxTransferX
// (transfer_matrix.hpp) at the frequency the chain is evaluated at.
struct UniformPiece {
  double length = 0.0;             // of one piece [m]
  double bending_stiffness = 0.0;  // E I [N m^2]
  double mass_per_length = 0.0;    // rho A [kg/m]
  int copies = 1;                  // >= 1
};

// One member of the Wittrick-Williams count joined from consecutive uniform pieces with nothing
// acting between them, in one plane, at whirl frequency omega.
struct ChainMember {
  // (w1, w1', w2, w2') -> (F1, M1, F2, M2), the sign convention of exact_element_stiffness.
  Eigen::Matrix4d stiffness = Eigen::Matrix4d::Zero();
  // J0 of the member: how many natural frequencies the member has strictly below omega with both
  // its ends clamped (its interior junctions free).
  int clamped_count = 0;
  // False when the member is at (or within rounding of) one of those clamped-clamped natural
  // frequencies, where its stiffness is unbounded and J0 jumps: the caller moves omega a little.
  bool reliable = true;
};

// The member joined from `pieces` (left to right, at least one) at whirl frequency omega [rad/s].
//
// Stiffness: from the product of the pieces' field transfer matrices (chain_stiffness,
// transfer_matrix.hpp), accurate to about n eps for n pieces whatever their lengths; a single
// piece is the exact element itself (element_stiffness.hpp).
//
// J0, by Wittrick-Williams applied to the member itself (Wittrick & Williams 1971, the
// substructure form): the chain of the first k pieces P_k, with both outer ends clamped, has
//   J_cc(P_k+1) = J_cc(P_k) + J_cc(piece k+1) + s(K_22(P_k) + K_11(piece k+1)),
// s the number of negative eigenvalues of the 2 x 2 block of the junction DOFs (w, w') and the
// pieces' own J_cc = 0 (x <= kMaxTransferX < 4.730, the first clamped-clamped root). A uniform
// member has J0 = 0; a non-uniform one can have J0 > 0 even when its x add up to less than 4.73
// (a heavy stiff piece between light flexible ones), which is why it is counted, not assumed.
ChainMember chain_member(std::span<const UniformPiece> pieces, double whirl_frequency);

}  // namespace rotor
