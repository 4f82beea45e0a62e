#pragma once
#include <complex>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "rotor/analysis/whirl.hpp"
#include "rotor/numerics/fe_assembly.hpp"

namespace rotor {

// Eigenanalysis works on the finite element model (FeAssembler), not on the exact dynamic
// stiffness: the exact matrix is transcendental in the whirl frequency omega (thesis eqs. 24-32),
// so its damped eigenvalues would need a nonlinear complex root search, while the finite element
// model is a matrix polynomial (a quadratic eigenproblem) whose lowest eigenvalues shift-invert
// Arnoldi on its banded matrices finds in O(n) per speed. Its accuracy is the mesh's: refine
// elements_per_section until the modes of interest settle.

// Outcome of one eigen solve, reported per spin speed, never thrown.
enum class EigenStatus {
  kOk,
  kSingularMass,       // the mass matrix is not positive definite (a massless DOF)
  kSingularStiffness,  // critical speeds: the stiffness is not positive definite (a free rotor)
  kNotConverged,       // LAPACK's QR iteration or the Arnoldi iteration failed
  // The shift-invert solve could not vouch that no mode below the highest one kept was missed
  // (damped_modes()); the modes found are returned but not vouched for.
  kUnverified,
};

std::string_view to_string(EigenStatus status);

// A mode whose log decrement is below this is unstable. Slightly below zero, not zero: an undamped
// rotor's eigenvalues come out of the QR algorithm with real parts of rounding size (relative
// 1e-12 and less on the thesis's models), which must not be reported as instability.
inline constexpr double kUnstableLogDecrement = -1e-6;

// One damped mode q(t) = Re(shape e^{lambda t}) of M q'' + (C + Omega G) q' + K q = 0
// (FeSystemMatrices), lambda = sigma + i omega_d with omega_d > 0 (its conjugate is the same mode).
struct DampedMode {
  std::complex<double> eigenvalue;  // lambda [1/s]
  double whirl_frequency = 0.0;     // damped natural frequency omega_d = Im lambda [rad/s]
  double natural_frequency = 0.0;   // |lambda| [rad/s], the undamped one for light damping
  double damping_ratio = 0.0;       // zeta = -Re lambda / |lambda|
  double log_decrement = 0.0;       // delta = -2 pi Re lambda / Im lambda (decay per period)
  // +1 forward, -1 backward, 0 planar: the direction in which the node of largest motion travels
  // its orbit, from the forward/backward circle split of (u, v) at that node (orbit.hpp); for a
  // mode with no displacement anywhere (a pure tilt), of (theta, psi) at the node of largest tilt.
  Whirl whirl = Whirl::kPlanar;
  std::size_t largest_motion_node = 0;  // mesh node whose orbit gave `whirl`
  // Complex amplitude of every global DOF (constrained DOFs 0), scaled so that the largest
  // displacement (u or v) is 1 (left unscaled for a pure tilt).
  std::vector<std::complex<double>> shape;

  bool unstable() const { return log_decrement < kUnstableLogDecrement; }
};

// The oscillatory modes at one spin speed, ascending in whirl frequency, backward before forward
// where two frequencies agree to 1e-6. Overdamped real eigenvalues are not modes of whirl and are
// left out, and so is a "pair" whose imaginary part is below 1e-8 of its modulus: a double real
// eigenvalue (critically damped) that rounding split into a complex pair, whose whirl frequency
// is noise (it would otherwise rank as mode 1 with a log decrement ~1e14).
struct DampedModes {
  double spin_speed = 0.0;  // [rad/s]
  EigenStatus status = EigenStatus::kOk;
  std::vector<DampedMode> modes;
};

// Damped complex eigenvalues of the finite element model at spin speed Omega [rad/s], bearings
// at their coefficients for Omega (for omega_c tables C = table / Omega, so Omega > 0 is needed
// there; Omega = 0 with such a bearing is a programmer error: the case reader rejects it).
// Keeps the lowest `count` modes by whirl frequency (all by default).
//
// Method (shift_invert_damped_modes.cpp): the quadratic M l^2 + (C + Omega G) l + K in its
// first companion form A x = l B x, x = (q, l q / s), s a frequency scale, solved by
// shift-invert Arnoldi (Spectra's implicitly restarted GenEigsSolver) on
//   T = (A - sigma B)^-1 B,  eigenvalues nu = 1 / (l - sigma),
// whose every application is ONE real banded LU solve of the quadratic at the shift,
// Q(sigma) = K + sigma (C + Omega G) + sigma^2 M (LAPACK dgbtrf, factored once per speed); memory
// O(n (nev + band)), time O(n nev^2) per speed. The shift is sigma = 0 (real arithmetic; the
// eigenvalues nearest the origin are the lowest modes), or a small negative real shift when K is
// singular (a rotor free to tilt about one bearing), which moves the rigid-body eigenvalue 0 off
// the pole of Q^-1.
//
// How missing a mode is prevented: the nev eigenvalues found are the nev nearest sigma, so every
// eigenvalue inside the disk |l - sigma| < R (R the distance of the farthest one found) is found.
// A mode left outside with whirl frequency below that of the highest mode kept, omega_c, would
// need |Re l - sigma| >= sqrt(R^2 - omega_c^2). nev is doubled until R >= 3 omega_c + |sigma|,
// so such a mode would have a damping ratio above 0.94 (or grow that fast): beyond any whirl
// mode of a rotor. A degenerate eigenvalue (the x/y pair of an isotropic rotor) is a limit of the
// method: a Krylov space of one start vector holds one vector per eigenvalue in exact arithmetic,
// and the second copy is found through rounding in the restarts (so on every isotropic test
// rotor, tests/shift_invert_eigen_test.cpp), not by construction.
// When the Krylov space would exceed half the state space (a small model, or `count`
// asks for nearly every mode) the set is not vouched for (kUnverified); damped_modes() then
// uses the dense solve instead, which misses nothing, for models of up to 800 DOFs.
DampedModes shift_invert_damped_modes(const FeAssembler& assembler,
                                      double spin_speed,
                                      std::size_t count);

// shift_invert_damped_modes(), or dense_damped_modes() where that is kUnverified and the model
// has at most 800 DOFs: the lowest `count` modes, vouched for or said not to be.
DampedModes damped_modes(const FeAssembler& assembler,
                         double spin_speed,
                         std::size_t count = std::numeric_limits<std::size_t>::max());

// The same modes from a dense QR algorithm (a test oracle, and damped_modes()'s fallback for
// small models): the first-order form x = (q, q'/s), s a frequency scale,
//   x' = [0, s I; -M^-1 K / s, -M^-1 (C + Omega G)] x,
// solved by LAPACK dgeev (balanced Hessenberg QR; dense, O((2n)^3) time, O(n^2) memory).
DampedModes dense_damped_modes(const FeAssembler& assembler,
                               double spin_speed,
                               std::size_t count = std::numeric_limits<std::size_t>::max());

// An undamped synchronous critical speed: Omega with det(K - Omega^2 (M - i G)) = 0, i.e. the
// unbalance response of the undamped model has a pole there (FeAssembler::assemble at
// omega = Omega with bearing damping dropped and bearing stiffness symmetrized). With no
// gyroscopic term these are the natural frequencies of the non-rotating undamped rotor.
struct FeCriticalSpeed {
  double spin_speed = 0.0;       // [rad/s]
  Whirl whirl = Whirl::kPlanar;  // as DampedMode::whirl (arbitrary for degenerate x/y pairs)
};

struct FeCriticalSpeeds {
  EigenStatus status = EigenStatus::kOk;
  std::vector<FeCriticalSpeed> speeds;  // ascending; a degenerate (isotropic) pair appears twice
};

// The lowest `count` undamped synchronous critical speeds of the finite element model: the
// Hermitian problem K q = Omega^2 (M - i G) q reduced with the Cholesky factor of K (which must be
// positive definite: every rigid-body motion restrained) to a standard Hermitian eigenproblem.
// Bearings at their coefficients for `bearing_speed` [rad/s] (constant tables: any value).
FeCriticalSpeeds fe_critical_speeds(const FeAssembler& assembler,
                                    std::size_t count,
                                    double bearing_speed = 0.0);

}  // namespace rotor
