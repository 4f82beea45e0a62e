#pragma once
#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <vector>

#include "rotor/model/mesh.hpp"
#include "rotor/model/rotor.hpp"
#include "rotor/numerics/band_matrix.hpp"
#include "rotor/numerics/fe_band_system.hpp"
#include "rotor/numerics/fe_beam_element.hpp"
#include "rotor/numerics/fe_options.hpp"
#include "rotor/numerics/system_assembler.hpp"

namespace rotor {

// The second-order system of the finite element model over its free DOFs (rigid-bearing DOFs
// removed), for spin speed Omega [rad/s]:
//   M q'' + (C + Omega G) q' + K q = f
// with M the shaft's consistent mass plus the disks and the seals' added mass, K the shaft's
// stiffness plus the bearings' and seals' stiffness at Omega (cross-coupled terms included, so K
// need not be symmetric), C their damping at Omega (for omega_c tables C = table / Omega, so
// Omega must be > 0 there), and G the skew-symmetric gyroscopic matrix of the disks (and of the
// shaft, for Timoshenko elements): G[theta, psi] = +I_P, G[psi, theta] = -I_P (disk.hpp).
struct FeSystemMatrices {
  std::vector<std::size_t> free_dofs;  // global DOF (conventions.hpp) of each row/column
  Eigen::MatrixXd mass, damping, gyroscopic, stiffness;
};

// Assembles the finite element model of a rotor (Ruhl's FINITE5 formulation for Bernoulli-Euler
// elements: Hermite cubic shaft elements with consistent mass; optionally Timoshenko elements)
// with the same disks, bearings, unbalances, DOF ordering (u, theta, v, psi) per node and
// half-bandwidth 7 as the exact DynamicStiffnessAssembler, so that the same banded solve and the
// same result types serve both formulations. Element matrices are computed once, at construction.
class FeAssembler final : public SystemAssembler {
 public:
  // `rotor` must be valid (validate()) and outlive the assembler. Timoshenko elements take the
  // shear modulus from the section's material (0 = E / 2.6, nu = 0.3), the shear coefficient
  // from circular_shear_coefficient() of the section's diameters (a section given by area and I
  // counts as solid), rho I from the section's second moment, and the shaft's gyroscopic matrix
  // from its polar moment 2 I (an axisymmetric section).
  FeAssembler(const Rotor& rotor, const FeOptions& options);

  const FeOptions& options() const { return options_; }

  // Fills `z` with the dynamic stiffness Z = K + i omega (C + Omega G) - omega^2 M of the full
  // model (bearing impedance from Bearing::impedance(Omega, omega), rigid DOFs constrained),
  // at spin speed Omega and whirl frequency omega [rad/s]: the contract of
  // DynamicStiffnessAssembler::assemble with the shaft elements replaced by finite elements.
  void assemble(double spin_speed, double whirl_frequency, BandMatrix& z) const override;

  // Dense M, C(Omega), G, K(Omega) over the free DOFs (FeSystemMatrices), for eigenanalysis.
  // `include_bearing_damping` = false leaves C zero and `symmetric_bearings` = true replaces each
  // bearing's stiffness matrix by its symmetric part (the undamped critical speed problem).
  // Omega must be > 0 when a bearing's damping is an omega_c table and damping is included.
  FeSystemMatrices system_matrices(double spin_speed,
                                   bool include_bearing_damping = true,
                                   bool symmetric_bearings = false) const;

  // The same M, C(Omega), G, K(Omega) (bearing damping included) in band form over the free DOFs:
  // O(n) memory and time, for the shift-invert eigen solve of large models.
  FeBandSystem band_system(double spin_speed) const;

 private:
  FeOptions options_;
  std::vector<BeamElementMatrices> element_matrices_;  // per mesh element
};

}  // namespace rotor
