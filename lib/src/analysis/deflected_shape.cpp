#include "rotor/analysis/deflected_shape.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/conventions.hpp"
#include "rotor/numerics/element_shape.hpp"

namespace rotor {
namespace {

// How many times a shape is retried on a finer mesh when it meets an element pole: first on
// every section's elements doubled, then quadrupled, ... (one doubling moves every element off
// its pole; see header).
constexpr int kMaxRefinements = 3;

// The mesh of refinement `refinement` (0 = one exact element per section) of `rotor`, as a rotor
// (kept alive in `storage`) and its discretization.
const Rotor& refined(const Rotor& rotor,
                     int refinement,
                     Rotor* storage,
                     Discretization* discretization) {
  if (refinement == 0) {
    *discretization = Discretization::kSections;
    return rotor;
  }
  *discretization = Discretization::kElements;
  *storage = subdivided(rotor, 1 << refinement);
  return *storage;
}

// Two critical speeds this close (relative) are one multiple critical speed.
constexpr double kMultipleRootTolerance = 1e-9;

// A real one-plane mode (w, w') per mesh node -> forward circular whirl on the 4 DOFs.
std::vector<std::complex<double>> forward_whirl_dofs(const std::vector<double>& planar) {
  const std::complex<double> minus_i(0.0, -1.0);
  std::vector<std::complex<double>> dofs(2 * planar.size());
  for (std::size_t m = 0; 2 * m < planar.size(); ++m) {
    dofs[dof_index(m, Dof::kU)] = planar[2 * m];
    dofs[dof_index(m, Dof::kTheta)] = planar[2 * m + 1];
    dofs[dof_index(m, Dof::kV)] = minus_i * planar[2 * m];
    dofs[dof_index(m, Dof::kPsi)] = minus_i * planar[2 * m + 1];
  }
  return dofs;
}

void normalize_real_shape(DeflectedShape& shape) {
  double largest = 0.0, signed_largest = 0.0;
  for (const std::complex<double>& value : shape.x)
    if (std::abs(value.real()) > largest)
      largest = std::abs(value.real()), signed_largest = value.real();
  if (largest == 0.0) return;
  const double scale = 1.0 / signed_largest;
  for (auto& value : shape.x) value *= scale;
  for (auto& value : shape.y) value *= scale;
}

}  // namespace

Rotor subdivided(const Rotor& rotor, int factor) {
  Rotor refined = rotor;
  for (Section& s : refined.sections) s.elements *= factor;
  return refined;
}

bool sample_deflected_shape(const Mesh& mesh,
                            const std::vector<std::complex<double>>& dofs,
                            double whirl_frequency,
                            int intervals,
                            DeflectedShape* shape) {
  assert(dofs.size() == mesh.dof_count() && intervals >= 1);
  *shape = DeflectedShape{};
  DeflectedShape out;
  for (std::size_t k = 0; k < mesh.elements.size(); ++k) {
    const Element& e = mesh.elements[k];
    const ExactElementShape element(e.length, e.bending_stiffness, e.mass_per_length,
                                    whirl_frequency);
    if (!element.valid()) return false;
    const std::size_t m = e.left_node;
    const Eigen::Vector4cd qx(dofs[dof_index(m, Dof::kU)], dofs[dof_index(m, Dof::kTheta)],
                              dofs[dof_index(m + 1, Dof::kU)], dofs[dof_index(m + 1, Dof::kTheta)]);
    const Eigen::Vector4cd qy(dofs[dof_index(m, Dof::kV)], dofs[dof_index(m, Dof::kPsi)],
                              dofs[dof_index(m + 1, Dof::kV)], dofs[dof_index(m + 1, Dof::kPsi)]);
    // A whole-section element is sampled as densely as its `parts` subdivisions would be.
    const int points = intervals * e.parts;
    for (int i = k == 0 ? 0 : 1; i <= points; ++i) {
      const double t = static_cast<double>(i) / points;
      const Eigen::Vector4cd w = element.weights(t).cast<std::complex<double>>();
      // The element ends are the nodes themselves, exactly.
      out.z.push_back(i == points ? mesh.node_positions[m + 1] : e.z_left + t * e.length);
      out.x.push_back(i == 0 ? qx(0) : i == points ? qx(2) : w.transpose() * qx);
      out.y.push_back(i == 0 ? qy(0) : i == points ? qy(2) : w.transpose() * qy);
    }
  }
  *shape = std::move(out);
  return true;
}

std::vector<DeflectedShape> critical_speed_shapes(const Rotor& rotor,
                                                  const std::vector<double>& speeds,
                                                  const CriticalSpeedOptions& options) {
  std::vector<DeflectedShape> shapes;
  // Nodal vectors of the current multiple critical speed, for orthogonalization.
  std::vector<std::vector<double>> cluster;
  double cluster_speed = -1.0;
  for (double speed : speeds) {
    if (!(std::abs(speed - cluster_speed) <= kMultipleRootTolerance * speed)) cluster.clear();
    cluster_speed = speed;
    DeflectedShape shape;
    for (int refinement = 0; refinement <= kMaxRefinements; ++refinement) {
      Rotor storage;
      Discretization discretization;
      const Rotor& model = refined(rotor, refinement, &storage, &discretization);
      CriticalSpeedSolver solver(model, options, discretization);
      // Earlier cluster vectors live on the unrefined mesh; on a refined one, project nothing.
      const std::vector<double> planar =
          solver.null_vector(speed, refinement == 0 ? cluster : std::vector<std::vector<double>>{});
      if (sample_deflected_shape(solver.mesh(), forward_whirl_dofs(planar), speed,
                                 std::max(1, kShapeIntervalsPerElement >> refinement), &shape)) {
        if (refinement == 0) cluster.push_back(planar);
        break;
      }
    }
    normalize_real_shape(shape);
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

ResponseShape response_shape(const Rotor& rotor, double spin_speed) {
  ResponseShape result;
  result.spin_speed = spin_speed;
  for (int refinement = 0; refinement <= kMaxRefinements; ++refinement) {
    Rotor storage;
    Discretization discretization;
    const Rotor& model = refined(rotor, refinement, &storage, &discretization);
    UnbalanceResponseSolver solver(model, discretization);
    const PointSolution solution = solver.solve(spin_speed);
    result.status = solution.status;
    if (solution.status == SolveStatus::kSingular) return result;
    if (sample_deflected_shape(solver.assembler().mesh(), solution.dofs, spin_speed,
                               std::max(1, kShapeIntervalsPerElement >> refinement), &result.shape))
      return result;
  }
  return result;
}

}  // namespace rotor
