#pragma once

#include <span>
#include <string>
#include <vector>

#include "rotor/plot/axis.hpp"
#include "rotor/plot/canvas.hpp"
#include "rotor/plot/scale.hpp"
#include "rotor/plot/series.hpp"
#include "rotor/plot/ticks.hpp"

namespace rotor::plot {

// The ticks of one axis with the multiplier its labels were scaled by (0 for none).
struct AxisTicks {
  std::vector<Tick> ticks{};
  int exponent = 0;
};

// Ticks for `axis` drawn over `scale` along `length` points; `vertical` selects the tighter
// spacing of a y axis. Shared by every Cartesian panel so all figures tick alike.
AxisTicks axis_ticks(const Axis& axis, const Scale& scale, double length, bool vertical);

// The domain of `axis`: its fixed range (widened around its centre when narrower than doubles
// can tick: widen_to_resolvable), else `nice_domain` of `values` with `pad_fraction`.
Domain axis_domain(const Axis& axis, std::span<const double> values, double pad_fraction);

// A rectangular plot area with its two scales: the common part of chart, shape and orbit
// panels. y grows upward on the page.
struct PlotFrame {
  Rect area{};
  Scale x{};
  Scale y{};
  AxisTicks x_ticks{};
  AxisTicks y_ticks{};

  // Canvas position of a data point; coordinates are NaN where a scale rejects the value.
  Point to_canvas(double xv, double yv) const;
};

// Widest y tick label and tallest x tick label, for margin layout.
double max_label_width(Canvas& canvas, const AxisTicks& ticks);
double label_height(Canvas& canvas);

// Light grid at major ticks (and at minor ticks of log axes), drawn under the data.
void draw_grid(Canvas& canvas, const PlotFrame& frame);

// Frame, outward ticks and, where asked, tick labels and the axes' multiplier notes. The x tick
// labels move down by `x_label_offset` when something (a rotor strip) sits under the frame.
void draw_axes(Canvas& canvas,
               const PlotFrame& frame,
               bool x_labels,
               bool y_labels,
               double x_label_offset = 0.0);

// An axis title: under the x tick labels, or rotated left of the y tick labels.
void draw_x_label(Canvas& canvas, const PlotFrame& frame, const std::string& markup, double y);
void draw_y_label(Canvas& canvas, const PlotFrame& frame, const std::string& markup, double x);

// The stroke a series is drawn with; `index` is its position, used when it has no colour.
Stroke series_stroke(const Series& series, int index);

// Draws a series into the frame, clipped to it: lines broken at unplaceable points, segments
// leaving the frame clipped in data space so huge values cannot overflow the device.
void draw_series(Canvas& canvas, const PlotFrame& frame, const Series& series, int index);

// Points along the series' drawn path (markers and line samples every few points) in canvas
// coordinates, used to find where a legend would hide the least.
void sample_series(const PlotFrame& frame, const Series& series, std::vector<Point>& out);

}  // namespace rotor::plot
