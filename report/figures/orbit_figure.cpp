#include "figures/orbit_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "figures/labels.hpp"
#include "rotor/analysis/orbit.hpp"
#include "rotor/conventions.hpp"

namespace rotor::figures {

plot::OrbitGrid orbit_grid(const Case& c,
                           const NodeDisplacements& displacements,
                           const std::vector<std::size_t>& nodes,
                           bool own_scales) {
  plot::OrbitGrid grid;
  const VibrationUnit unit = vibration_unit(c.units);
  grid.unit = markup(unit.name);
  grid.own_scales = own_scales;
  if (displacements.x.empty()) return grid;
  for (std::size_t node : nodes) {
    const std::complex<double> x = displacements.x[node] * unit.per_metre;
    const std::complex<double> y = displacements.y[node] * unit.per_metre;
    const Orbit orbit = whirl_orbit(x, y);
    const std::string_view whirl = to_string(orbit.whirl);
    grid.panels.push_back({fmt::format("node {} — {}", node + 1, whirl), x, y});
  }
  return grid;
}

std::vector<std::size_t> orbit_stations(const Case& c, std::size_t peak_node) {
  std::set<std::size_t> first{peak_node}, disks;
  for (const Probe& p : c.probes) first.insert(p.node);
  for (const Bearing& b : c.rotor.bearings) first.insert(b.node);
  for (const Disk& d : c.rotor.disks)
    if (!first.contains(d.node)) disks.insert(d.node);
  std::vector<std::size_t> chosen(first.begin(), first.end());
  if (chosen.size() > kMaxOrbitPanels) {
    // More probes and bearings than panels: the peak's node and an even spread of the rest.
    std::vector<std::size_t> spread{peak_node};
    std::vector<std::size_t> rest;
    for (std::size_t n : chosen)
      if (n != peak_node) rest.push_back(n);
    const std::size_t want = kMaxOrbitPanels - 1;
    for (std::size_t i = 0; i < want; ++i) spread.push_back(rest[i * rest.size() / want]);
    std::sort(spread.begin(), spread.end());
    return spread;
  }
  const std::vector<std::size_t> disk_nodes(disks.begin(), disks.end());
  const std::size_t room = kMaxOrbitPanels - chosen.size();
  if (disk_nodes.size() <= room) {
    chosen.insert(chosen.end(), disk_nodes.begin(), disk_nodes.end());
  } else {
    for (std::size_t i = 0; i < room; ++i)
      chosen.push_back(disk_nodes[(2 * i + 1) * disk_nodes.size() / (2 * room)]);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace rotor::figures
