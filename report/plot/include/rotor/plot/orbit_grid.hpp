#pragma once

#include <complex>
#include <string>
#include <vector>

#include "rotor/plot/canvas.hpp"

namespace rotor::plot {

enum class Whirl { kForward, kBackward, kStraight };

// Direction of travel of the orbit x(t) = Re(X e^{iwt}), y(t) = Re(Y e^{iwt}) for w > 0, with
// +x to the right and +y up: forward is counter-clockwise (same sense as the spin). kStraight
// when the orbit is (numerically) a line segment or a point.
Whirl whirl_direction(std::complex<double> x, std::complex<double> y);

// One node at one speed. The label (Pango markup) is drawn as given, e.g.
// "node 3 — forward"; `whirl_direction` helps build it.
struct OrbitPanel {
  std::string label{};
  std::complex<double> x{};
  std::complex<double> y{};
};

// A grid of whirl orbits. Each panel shows the ellipse, an arrow in the direction of travel, a
// filled dot at t = 0 (the keyphasor mark) and a crosshair through the static position. With one
// scale (the default) amplitudes compare by eye and the scale is stated once, as a scale bar
// labelled "<length> <unit>" under the grid; with `own_scales` every panel is scaled to its own
// orbit (a bearing's orbit is then not a dot beside a disk's) and states its half-width,
// "±<extent> <unit>", in its lower left corner.
struct OrbitGrid {
  std::string title{};  // Pango markup; may be empty
  std::vector<OrbitPanel> panels{};
  std::string unit = "in";  // Pango markup, appended to the scale bar length
  int columns = 0;          // 0 picks about as many columns as fit squarely
  bool own_scales = false;
};

// The half-width of every panel's square view, in displacement units, as `draw` uses it: the
// largest orbit extent over all panels, rounded up to a 1-2-5 number.
double orbit_grid_extent(const OrbitGrid& grid);

// The half-width of one panel's own view (own_scales): its orbit's extent rounded up the same way.
double orbit_panel_extent(const OrbitPanel& panel);

void draw(const OrbitGrid& grid, Canvas& canvas, double width, double height);

}  // namespace rotor::plot
