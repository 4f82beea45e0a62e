#pragma once
#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

#include "rotor/model/mesh.hpp"
#include "rotor/model/rotor.hpp"
#include "rotor/numerics/band_matrix.hpp"
#include "rotor/numerics/solve_status.hpp"

namespace rotor {

// Per-thread storage a formulation's solve_unbalance() reuses from one speed to the next (made by
// its make_workspace()); opaque to callers.
struct SolveWorkspace {
  virtual ~SolveWorkspace() = default;
};

// The system Z(Omega, omega) q = F(Omega) of a rotor on a mesh, whatever formulates the shaft:
// exact elements (DynamicStiffnessAssembler, dynamic_stiffness.hpp) or finite elements
// (FeAssembler, fe_assembly.hpp). The DOF ordering (u, theta, v, psi per mesh node,
// conventions.hpp), the band layout, the unbalance forces and the rigid-support constraints are
// the same for both and live here; a formulation supplies assemble(). One solver
// (unbalance_response.hpp) serves both.
//
// Built once per rotor; assemble() and unbalance_forces() are const and touch only their output,
// so one assembler may serve many threads.
class SystemAssembler {
 public:
  // Half-bandwidth 7: an element couples the 8 DOFs of two adjacent nodes.
  static constexpr int kHalfBandwidth = 7;

  virtual ~SystemAssembler() = default;
  SystemAssembler(const SystemAssembler&) = delete;
  SystemAssembler& operator=(const SystemAssembler&) = delete;

  const Rotor& rotor() const { return *rotor_; }
  const Mesh& mesh() const { return mesh_; }
  std::size_t dof_count() const { return mesh_.dof_count(); }

  // A matrix of the right size and bandwidth for assemble().
  BandMatrix make_matrix() const;

  // Fills `z` with Z at spin speed Omega and whirl frequency omega [rad/s], rigid-support DOFs
  // constrained (BandMatrix::constrain).
  virtual void assemble(double spin_speed, double whirl_frequency, BandMatrix& z) const = 0;

  // Fills `forces` with the synchronous unbalance forces at spin speed Omega [N]: at each
  // unbalance's node, F_u = U Omega^2 e^{i phi} and F_v = -i F_u (the rotating force lags 90
  // degrees in y; conventions.hpp); zero at constrained DOFs.
  void unbalance_forces(double spin_speed, std::vector<std::complex<double>>& forces) const;

  // Global DOFs held at zero by rigid bearings (u and v of their nodes), ascending.
  const std::vector<std::size_t>& constrained_dofs() const { return constrained_; }

  // Storage for solve_unbalance(), one per thread.
  virtual std::unique_ptr<SolveWorkspace> make_workspace() const;

  // The synchronous unbalance response Z(Omega, Omega) q = F(Omega) at spin speed Omega [rad/s]:
  // q on every mesh DOF into `dofs` (resized to dof_count(); meaningless when the status is
  // kSingular), the reciprocal condition estimate of the system solved into `rcond` (may be
  // null). `workspace` must come from this assembler's make_workspace(). The default assembles
  // the whole band and solves it (BandMatrix::solve_in_place); a formulation may solve a smaller
  // equivalent system instead.
  virtual SolveStatus solve_unbalance(double spin_speed,
                                      SolveWorkspace& workspace,
                                      std::vector<std::complex<double>>& dofs,
                                      double* rcond) const;

 protected:
  // `rotor` must be valid (validate()) and outlive the assembler; `mesh` is its mesh.
  SystemAssembler(const Rotor& rotor, Mesh mesh);

  // The default solve_unbalance() on a matrix from make_matrix().
  SolveStatus solve_banded(double spin_speed,
                           BandMatrix& matrix,
                           std::vector<std::complex<double>>& dofs,
                           double* rcond) const;

  // Adds the unbalance forces of unbalance_forces() to `forces` (already sized) of a system whose
  // node for user node n is node_of_user[n] (4 DOFs per node, conventions.hpp); rigid-support
  // DOFs are left to the caller.
  void add_unbalance_forces(double spin_speed,
                            const std::vector<std::size_t>& node_of_user,
                            std::vector<std::complex<double>>& forces) const;

 private:
  const Rotor* rotor_;
  Mesh mesh_;
  std::vector<std::size_t> constrained_;
};

}  // namespace rotor
