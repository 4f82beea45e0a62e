#pragma once
#include <complex>
#include <cstddef>
#include <functional>
#include <vector>

#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/model/rotor.hpp"

namespace rotor {

// A local maximum of a node's major semi-axis over spin speed.
struct ResponsePeak {
  std::size_t node = 0;     // user node, 0-based
  double spin_speed = 0.0;  // [rad/s], refined between the sweep's grid points
  double major = 0.0;       // major semi-axis at spin_speed [m]; meaningless when unbounded
  // True when the peak is an undamped resonance: the response grows without bound toward
  // spin_speed (the refinement met a singular system or kept growing to the tolerance).
  bool unbounded = false;
};

// Finds the interior local maxima of the major semi-axis of `node` in `response` (a grid point
// higher than its left neighbour and not lower than its right one; singular points count as
// infinitely high; a point below 1e-8 of the largest response anywhere on the rotor at that speed
// is rounding noise and never a peak) and refines each by golden-section search on the exact
// response between its neighbours, to `relative_tolerance` in speed.
std::vector<ResponsePeak> response_peaks(UnbalanceResponseSolver& solver,
                                         const UnbalanceResponse& response,
                                         std::size_t node,
                                         double relative_tolerance = 1e-10);

// The peaks of every node in `nodes`, in that order (the noise floor computed once).
std::vector<ResponsePeak> response_peaks(UnbalanceResponseSolver& solver,
                                         const UnbalanceResponse& response,
                                         const std::vector<std::size_t>& nodes,
                                         double relative_tolerance = 1e-10);

// The displacement (X, Y) [m] of a user node at a spin speed [rad/s] from any formulation
// (exact, finite element, one-mass): a status, and the values when not singular.
using NodeDisplacementFunction = std::function<SolveStatus(
    double spin_speed, std::size_t node, std::complex<double>* x, std::complex<double>* y)>;

// The same search on any formulation's response: `displacement` re-solves between grid points,
// and `conservative` says that every peak is an undamped resonance (is_conservative()).
std::vector<ResponsePeak> response_peaks(const NodeDisplacementFunction& displacement,
                                         bool conservative,
                                         const UnbalanceResponse& response,
                                         std::size_t node,
                                         double relative_tolerance = 1e-10);

// The largest major semi-axis over every node at each speed of `response` (infinite where
// singular): the reference of the noise floor above. O(speeds x nodes); a caller searching many
// nodes of one response computes it once and passes it to the overload below.
std::vector<double> largest_major_per_speed(const UnbalanceResponse& response);

// response_peaks() with largest_major_per_speed(response) given.
std::vector<ResponsePeak> response_peaks(const NodeDisplacementFunction& displacement,
                                         bool conservative,
                                         const UnbalanceResponse& response,
                                         const std::vector<double>& largest_major,
                                         std::size_t node,
                                         double relative_tolerance = 1e-10);

}  // namespace rotor
