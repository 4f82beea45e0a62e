#include "rotor/numerics/system_assembler.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

#include "rotor/conventions.hpp"

namespace rotor {

SystemAssembler::SystemAssembler(const Rotor& rotor, Mesh mesh)
    : rotor_(&rotor), mesh_(std::move(mesh)) {
  assert(validate(rotor).empty());
  for (const Bearing& b : rotor.bearings) {
    if (!b.rigid) continue;
    const std::size_t m = mesh_.mesh_node_of_user[b.node];
    constrained_.push_back(dof_index(m, Dof::kU));
    constrained_.push_back(dof_index(m, Dof::kV));
  }
  std::sort(constrained_.begin(), constrained_.end());
  constrained_.erase(std::unique(constrained_.begin(), constrained_.end()), constrained_.end());
}

BandMatrix SystemAssembler::make_matrix() const {
  return BandMatrix(dof_count(), kHalfBandwidth, kHalfBandwidth);
}

namespace {

// The default workspace: the whole band matrix.
struct BandWorkspace final : SolveWorkspace {
  explicit BandWorkspace(BandMatrix m) : matrix(std::move(m)) {}
  BandMatrix matrix;
};

}  // namespace

std::unique_ptr<SolveWorkspace> SystemAssembler::make_workspace() const {
  return std::make_unique<BandWorkspace>(make_matrix());
}

SolveStatus SystemAssembler::solve_unbalance(double spin_speed,
                                             SolveWorkspace& workspace,
                                             std::vector<std::complex<double>>& dofs,
                                             double* rcond) const {
  return solve_banded(spin_speed, static_cast<BandWorkspace&>(workspace).matrix, dofs, rcond);
}

SolveStatus SystemAssembler::solve_banded(double spin_speed,
                                          BandMatrix& matrix,
                                          std::vector<std::complex<double>>& dofs,
                                          double* rcond) const {
  assemble(spin_speed, spin_speed, matrix);
  unbalance_forces(spin_speed, dofs);
  return matrix.solve_in_place(dofs, rcond);
}

void SystemAssembler::add_unbalance_forces(double spin_speed,
                                           const std::vector<std::size_t>& node_of_user,
                                           std::vector<std::complex<double>>& forces) const {
  const double w2 = spin_speed * spin_speed;
  for (const Unbalance& u : rotor_->unbalances) {
    const std::size_t m = node_of_user[u.node];
    const std::complex<double> f = u.mass_eccentricity * w2 * std::polar(1.0, u.phase);
    forces[dof_index(m, Dof::kU)] += f;                                    // U Omega^2 e^{i phi}
    forces[dof_index(m, Dof::kV)] += std::complex<double>(0.0, -1.0) * f;  // lags 90 degrees
  }
}

void SystemAssembler::unbalance_forces(double spin_speed,
                                       std::vector<std::complex<double>>& forces) const {
  forces.assign(dof_count(), 0.0);
  add_unbalance_forces(spin_speed, mesh_.mesh_node_of_user, forces);
  for (std::size_t dof : constrained_) forces[dof] = 0.0;
}

}  // namespace rotor
