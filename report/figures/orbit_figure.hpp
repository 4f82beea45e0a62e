#pragma once
// Whirl orbits along the rotor at one speed, to one scale (thesis appendix B ellipses).
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include "rotor/analysis/response_model.hpp"
#include "rotor/case.hpp"
#include "rotor/plot/orbit_grid.hpp"

namespace rotor::figures {

// One panel per node of `nodes` (0-based), labelled "node n — forward/backward", amplitudes in
// the case's length unit (displacements of every user node, from ResponseModel). A singular
// solution gives a grid without panels.
plot::OrbitGrid orbit_grid(const Case& c,
                           const NodeDisplacements& displacements,
                           const std::vector<std::size_t>& nodes);

}  // namespace rotor::figures
