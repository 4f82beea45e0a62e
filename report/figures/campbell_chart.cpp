#include "figures/campbell_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "rotor/conventions.hpp"

namespace rotor::figures {

plot::XYChart campbell_chart(const CampbellDiagram& diagram) {
  plot::XYChart chart;
  chart.x = {"Spin speed (rpm)"};
  chart.y = {"Whirl frequency (rpm)"};
  if (diagram.points.empty()) return chart;
  std::size_t modes = 0;
  for (const DampedModes& p : diagram.points) modes = std::max(modes, p.modes.size());
  for (std::size_t m = 0; m < modes; ++m) {
    plot::Series s;
    s.label = fmt::format("mode {}", m + 1);
    s.colour = static_cast<int>(m);
    for (const DampedModes& p : diagram.points) {
      s.x.push_back(rad_per_s_to_rpm(p.spin_speed));
      s.y.push_back(m < p.modes.size() ? rad_per_s_to_rpm(p.modes[m].whirl_frequency)
                                       : std::numeric_limits<double>::quiet_NaN());
    }
    chart.series.push_back(std::move(s));
  }
  plot::Series sync;
  sync.label = "1× (synchronous)";
  const double lo = rad_per_s_to_rpm(diagram.points.front().spin_speed);
  const double hi = rad_per_s_to_rpm(diagram.points.back().spin_speed);
  sync.x = {lo, hi};
  sync.y = {lo, hi};
  sync.colour = 6;
  sync.dash = {5.0, 2.5};
  chart.series.push_back(std::move(sync));
  return chart;
}

}  // namespace rotor::figures
