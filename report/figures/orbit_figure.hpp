#pragma once
// Whirl orbits along the rotor at one speed (thesis appendix B ellipses).
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include "rotor/analysis/response_model.hpp"
#include "rotor/case.hpp"
#include "rotor/plot/orbit_grid.hpp"

namespace rotor::figures {

// One panel per node of `nodes` (0-based), labelled "node n — forward/backward", amplitudes in
// µm (SI case) or mils (US case), vibration_unit (displacements of every user node, from
// ResponseModel). `own_scales`: every panel to its own scale (plot::OrbitGrid). A singular
// solution gives a grid without panels.
plot::OrbitGrid orbit_grid(const Case& c,
                           const NodeDisplacements& displacements,
                           const std::vector<std::size_t>& nodes,
                           bool own_scales = false);

// The nodes (0-based, ascending) a design report draws orbits at: every probe's, bearing's and
// disk's node (where an engineer reads or limits vibration), with `peak_node` (the station whose
// response peak the orbits are at) among them. Beyond kMaxOrbitPanels, the probes' and
// bearings' nodes and `peak_node` first, then disks' nodes evenly spread, up to kMaxOrbitPanels.
inline constexpr std::size_t kMaxOrbitPanels = 12;
std::vector<std::size_t> orbit_stations(const Case& c, std::size_t peak_node);

}  // namespace rotor::figures
