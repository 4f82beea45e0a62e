#pragma once
#include <complex>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "rotor/numerics/fe_assembly.hpp"

namespace rotor {

// Eigenanalysis works on the finite element model (FeAssembler), not on the exact dynamic
// stiffness: the exact matrix is transcendental in the whirl frequency omega (thesis eqs. 24-32),
// so its damped eigenvalues would need a nonlinear complex root search, while the finite element
// model is a matrix polynomial whose eigenvalues a dense QR algorithm finds all at once. Its
// accuracy is the mesh's: refine elements_per_section until the modes of interest settle.

// Outcome of one eigen solve, reported per spin speed, never thrown.
enum class EigenStatus {
  kOk,
  kSingularMass,       // the mass matrix is not positive definite (a massless DOF)
  kSingularStiffness,  // critical speeds: the stiffness is not positive definite (a free rotor)
  kNotConverged,       // LAPACK's QR iteration failed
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
  int whirl = 0;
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
// The first-order form x = (q, q'/s), s a frequency scale,
//   x' = [0, s I; -M^-1 K / s, -M^-1 (C + Omega G)] x,
// is solved by LAPACK dgeev (balanced Hessenberg QR; dense, O((2n)^3)). Keeps the lowest
// `count` modes (all by default).
DampedModes damped_modes(const FeAssembler& assembler,
                         double spin_speed,
                         std::size_t count = std::numeric_limits<std::size_t>::max());

// An undamped synchronous critical speed: Omega with det(K - Omega^2 (M - i G)) = 0, i.e. the
// unbalance response of the undamped model has a pole there (FeAssembler::assemble at
// omega = Omega with bearing damping dropped and bearing stiffness symmetrized). With no
// gyroscopic term these are the natural frequencies of the non-rotating undamped rotor.
struct FeCriticalSpeed {
  double spin_speed = 0.0;  // [rad/s]
  int whirl = 0;            // as DampedMode::whirl (arbitrary for degenerate x/y pairs)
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
