#include "rotor/analysis/response_peaks.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace rotor {
namespace {

double major_or_infinity(const UnbalanceResponse& r, std::size_t speed, std::size_t node) {
  if (r.status[speed] == SolveStatus::kSingular) return std::numeric_limits<double>::infinity();
  return r.orbit(speed, node).major;
}

}  // namespace

std::vector<ResponsePeak> response_peaks(UnbalanceResponseSolver& solver,
                                         const UnbalanceResponse& response,
                                         std::size_t node,
                                         double relative_tolerance) {
  return response_peaks(solver, response, std::vector<std::size_t>{node}, relative_tolerance);
}

std::vector<ResponsePeak> response_peaks(UnbalanceResponseSolver& solver,
                                         const UnbalanceResponse& response,
                                         const std::vector<std::size_t>& nodes,
                                         double relative_tolerance) {
  const bool conservative = is_conservative(solver.assembler().rotor());
  const std::vector<double> largest_major = largest_major_per_speed(response);
  // Nodes are independent: they run on all cores, each thread with its own solver on the shared
  // assembler, and are gathered in the order asked (the same result on any number of threads).
  std::vector<std::vector<ResponsePeak>> per_node(nodes.size());
  const long count = static_cast<long>(nodes.size());
#pragma omp parallel if (count > 1)
  {
    UnbalanceResponseSolver local(solver.shared_assembler());
    const NodeDisplacementFunction displacement =
        [&local](double spin_speed, std::size_t n, std::complex<double>* x,
                 std::complex<double>* y) { return local.node_displacement(spin_speed, n, x, y); };
#pragma omp for schedule(dynamic, 1)
    for (long i = 0; i < count; ++i)
      per_node[i] = response_peaks(displacement, conservative, response, largest_major, nodes[i],
                                   relative_tolerance);
  }
  std::vector<ResponsePeak> peaks;
  for (const std::vector<ResponsePeak>& found : per_node)
    peaks.insert(peaks.end(), found.begin(), found.end());
  return peaks;
}

std::vector<double> largest_major_per_speed(const UnbalanceResponse& response) {
  std::vector<double> largest(response.spin_speeds.size(), 0.0);
  for (std::size_t k = 0; k < largest.size(); ++k)
    for (std::size_t m = 0; m < response.node_count; ++m)
      largest[k] = std::max(largest[k], major_or_infinity(response, k, m));
  return largest;
}

std::vector<ResponsePeak> response_peaks(const NodeDisplacementFunction& displacement,
                                         bool conservative,
                                         const UnbalanceResponse& response,
                                         std::size_t node,
                                         double relative_tolerance) {
  return response_peaks(displacement, conservative, response, largest_major_per_speed(response),
                        node, relative_tolerance);
}

std::vector<ResponsePeak> response_peaks(const NodeDisplacementFunction& displacement,
                                         bool conservative,
                                         const UnbalanceResponse& response,
                                         const std::vector<double>& rotor_max,
                                         std::size_t node,
                                         double relative_tolerance) {
  assert(rotor_max.size() == response.spin_speeds.size());
  std::vector<ResponsePeak> peaks;
  const std::size_t n = response.spin_speeds.size();
  auto major_at = [&](double spin_speed, bool* singular) {
    std::complex<double> x, y;
    const SolveStatus status = displacement(spin_speed, node, &x, &y);
    *singular = status == SolveStatus::kSingular;
    return *singular ? std::numeric_limits<double>::infinity() : whirl_orbit(x, y).major;
  };
  // rotor_max: the largest major semi-axis over the whole rotor at each speed. A node whose
  // response is below kNoiseFloor of it (a node of the excited mode, or a point that the unbalance
  // pattern leaves still by symmetry) holds only rounding noise, whose wiggles are not peaks.
  constexpr double kNoiseFloor = 1e-8;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double left = major_or_infinity(response, k - 1, node);
    const double here = major_or_infinity(response, k, node);
    const double right = major_or_infinity(response, k + 1, node);
    if (!(here > left && here >= right)) continue;
    // At a singular grid point `here` and rotor_max[k] are both infinite, so the node is judged
    // by its neighbours: a node only rounding noise moves there (a support) is no peak either.
    const bool noise = std::isinf(here) ? !(left > kNoiseFloor * rotor_max[k - 1] ||
                                            right > kNoiseFloor * rotor_max[k + 1])
                                        : !(here > kNoiseFloor * rotor_max[k]);
    if (noise) continue;
    // Golden-section search for the maximum in [speed k-1, speed k+1] (the grid maximum lies
    // inside, so the bracket holds a maximum of the exact response).
    constexpr double kInvPhi = 0.6180339887498949;
    double a = response.spin_speeds[k - 1], b = response.spin_speeds[k + 1];
    if (a > b) std::swap(a, b);
    bool singular_c = false, singular_d = false;
    double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
    double fc = major_at(c, &singular_c), fd = major_at(d, &singular_d);
    bool met_singular = singular_c || singular_d;
    while (b - a > relative_tolerance * 0.5 * (a + b)) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - kInvPhi * (b - a);
        fc = major_at(c, &singular_c);
        met_singular = met_singular || singular_c;
      } else {
        a = c, c = d, fc = fd;
        d = a + kInvPhi * (b - a);
        fd = major_at(d, &singular_d);
        met_singular = met_singular || singular_d;
      }
    }
    ResponsePeak peak;
    peak.node = node;
    peak.spin_speed = 0.5 * (a + b);
    bool singular = false;
    peak.major = major_at(peak.spin_speed, &singular);
    // An undamped resonance: a conservative rotor's peaks are poles; any rotor's peak is one
    // where the refinement met a singular system.
    peak.unbounded = conservative || singular || met_singular || !std::isfinite(peak.major);
    peaks.push_back(peak);
  }
  return peaks;
}

}  // namespace rotor
