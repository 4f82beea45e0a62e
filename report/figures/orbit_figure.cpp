#include "figures/orbit_figure.hpp"

#include <fmt/format.h>

#include "rotor/analysis/orbit.hpp"
#include "rotor/conventions.hpp"

namespace rotor::figures {

plot::OrbitGrid orbit_grid(const Case& c,
                           const NodeDisplacements& displacements,
                           const std::vector<std::size_t>& nodes) {
  plot::OrbitGrid grid;
  grid.unit = std::string(c.units.length_name());
  if (displacements.x.empty()) return grid;
  const double to_case = 1.0 / c.units.length;
  for (std::size_t node : nodes) {
    const std::complex<double> x = displacements.x[node] * to_case;
    const std::complex<double> y = displacements.y[node] * to_case;
    const Orbit orbit = whirl_orbit(x, y);
    const std::string_view whirl = to_string(orbit.whirl);
    grid.panels.push_back({fmt::format("node {} — {}", node + 1, whirl), x, y});
  }
  return grid;
}

}  // namespace rotor::figures
