#pragma once
// Internals shared by the dense (eigen_analysis.cpp) and the shift-invert
// (shift_invert_damped_modes.cpp) damped eigen solvers: how an eigenpair becomes a DampedMode and
// how modes are ordered, so that both give the same modes in the same order.
#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <vector>

#include "rotor/analysis/eigen_analysis.hpp"

namespace rotor::detail {

// Expands a free-DOF vector to every global DOF (constrained ones zero), scales it so that its
// largest displacement is 1 and finds the node of largest motion and its whirl direction.
void describe_shape(const FeAssembler& assembler,
                    const std::vector<std::size_t>& free_dofs,
                    const Eigen::VectorXcd& vector,
                    std::vector<std::complex<double>>* shape,
                    std::size_t* largest_motion_node,
                    int* whirl);

// The DampedMode of eigenvalue lambda (Im lambda > 0) [1/s] and right eigenvector `vector` over
// the free DOFs `free_dofs`.
DampedMode damped_mode(const FeAssembler& assembler,
                       const std::vector<std::size_t>& free_dofs,
                       std::complex<double> eigenvalue,
                       const Eigen::VectorXcd& vector);

// Ascending whirl frequency, backward before forward where frequencies agree to 1e-6
// (DampedModes).
void sort_modes(std::vector<DampedMode>& modes);

// How many eigenvalues a shift-invert solve asks for at first. A solve at one speed of a sweep
// (Campbell) learns how many it needed to enclose its modes (the disk of eigen_analysis.hpp) and
// starts the solves at the other speeds from that, instead of from 2 count + 8 and growing: the
// retries were half the cost of every solve. The modes found do not depend on it beyond rounding
// (they are the same lowest modes, each converged to the same tolerance); for the same bytes on
// any number of threads the value passed to every speed must not depend on the order in which
// speeds are solved.
struct KrylovSize {
  double eigenvalues = 0.0;  // 0: the default, 2 count + 8
};

// shift_invert_damped_modes() and damped_modes() (eigen_analysis.hpp) starting from
// krylov->eigenvalues (when larger than the default), and setting it to the number that sufficed
// (left unchanged where the solve failed or fell back to the dense one). krylov may be null.
DampedModes shift_invert_damped_modes(const FeAssembler& assembler,
                                      double spin_speed,
                                      std::size_t count,
                                      KrylovSize* krylov);
DampedModes damped_modes(const FeAssembler& assembler,
                         double spin_speed,
                         std::size_t count,
                         KrylovSize* krylov);

// Imaginary parts below this times the modulus are a rounding-split double real eigenvalue, not a
// mode of whirl (DampedModes).
inline constexpr double kRealPairTolerance = 1e-8;

}  // namespace rotor::detail
