#include "rotor/plot/plot_frame.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "rotor/plot/theme.hpp"

namespace rotor::plot {
namespace {

// Extra space past the frame, in unit coordinates, that segments are clipped to before being
// handed to the device: far enough that the visual clip decides what shows, near enough that
// coordinates stay small.
constexpr double kUnitLo = -1.0;
constexpr double kUnitHi = 2.0;

struct Segment {
  Point a;
  Point b;
  bool a_moved = false;
  bool b_moved = false;
};

// Liang-Barsky clip of a segment in unit coordinates.
std::optional<Segment> clip_unit(Point a, Point b) {
  double t0 = 0.0;
  double t1 = 1.0;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - kUnitLo, kUnitHi - a.x, a.y - kUnitLo, kUnitHi - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return std::nullopt;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return std::nullopt;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return std::nullopt;
      t1 = std::min(t1, r);
    }
  }
  return Segment{
      {a.x + t0 * dx, a.y + t0 * dy}, {a.x + t1 * dx, a.y + t1 * dy}, t0 > 0.0, t1 < 1.0};
}

Point unit_of(const PlotFrame& f, double xv, double yv) {
  return {f.x.to_unit(xv), f.y.to_unit(yv)};
}

bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

Point unit_to_canvas(const PlotFrame& f, Point u) {
  return {f.area.x + u.x * f.area.width, f.area.bottom() - u.y * f.area.height};
}

// Calls `piece` with each connected run of the series in canvas coordinates.
template <typename F>
void for_each_piece(const PlotFrame& f, const Series& s, F&& piece) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<Point> run;
  const auto flush = [&] {
    if (!run.empty()) piece(run);
    run.clear();
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Point u = unit_of(f, s.x[i], s.y[i]);
    if (!finite(u)) {
      flush();
      continue;
    }
    if (i == 0 || !finite(unit_of(f, s.x[i - 1], s.y[i - 1]))) {
      // A run starts; an isolated point stays a one-point run if nothing follows.
      if (u.x >= kUnitLo && u.x <= kUnitHi && u.y >= kUnitLo && u.y <= kUnitHi) {
        run.push_back(unit_to_canvas(f, u));
      }
      continue;
    }
    const Point prev = unit_of(f, s.x[i - 1], s.y[i - 1]);
    const auto seg = clip_unit(prev, u);
    if (!seg) {
      flush();
      continue;
    }
    if (seg->a_moved || run.empty()) {
      flush();
      run.push_back(unit_to_canvas(f, seg->a));
    }
    run.push_back(unit_to_canvas(f, seg->b));
    if (seg->b_moved) flush();
  }
  flush();
}

TextStyle tick_style(HAlign h, VAlign v) {
  TextStyle t;
  t.size_pt = kTheme.tick_pt;
  t.colour = kTheme.text;
  t.halign = h;
  t.valign = v;
  return t;
}

}  // namespace

Domain axis_domain(const Axis& axis, std::span<const double> values, double pad_fraction) {
  if (axis.range) {
    // A range narrower than doubles can tick ([1, 1.0000000000000004]) is widened a little
    // around its centre rather than drawn with ticks that would coincide.
    const Domain d = widen_to_resolvable(*axis.range);
    const bool ok = std::isfinite(d.lo) && std::isfinite(d.hi) &&
                    axis.range->lo != axis.range->hi &&
                    (axis.kind == ScaleKind::kLinear || (d.lo > 0.0 && d.hi > 0.0));
    if (ok) return d;
  }
  Domain d = nice_domain(values, axis.kind, pad_fraction);
  if (axis.kind == ScaleKind::kLinear && axis.tick_step > 0.0) {
    // Forced steps (phase every 90 deg) should also bound the axis.
    const double s = axis.tick_step;
    d = {std::floor(d.lo / s + 1e-9) * s, std::ceil(d.hi / s - 1e-9) * s};
    if (!(d.hi > d.lo)) d.hi = d.lo + s;
  }
  return d;
}

AxisTicks axis_ticks(const Axis& axis, const Scale& scale, double length, bool vertical) {
  const Domain d = scale.domain();
  AxisTicks out;
  if (axis.kind == ScaleKind::kLog10) {
    out.ticks = locate_log10(d.lo, d.hi, length, vertical ? 26.0 : 40.0);
    const bool decades = std::any_of(out.ticks.begin(), out.ticks.end(), [](const Tick& t) {
      return t.label.find("<sup>") != std::string::npos;
    });
    if (!decades) out.exponent = linear_label_exponent(d.lo, d.hi);
  } else {
    out.ticks = axis.tick_step > 0.0
                    ? locate_linear_step(d.lo, d.hi, axis.tick_step)
                    : locate_linear(d.lo, d.hi, length,
                                    vertical ? kVerticalTickSpacing : kHorizontalTickSpacing);
    out.exponent = linear_label_exponent(d.lo, d.hi);
  }
  return out;
}

Point PlotFrame::to_canvas(double xv, double yv) const {
  return unit_to_canvas(*this, unit_of(*this, xv, yv));
}

double max_label_width(Canvas& canvas, const AxisTicks& ticks) {
  double w = 0.0;
  const TextStyle style = tick_style(HAlign::kRight, VAlign::kMiddle);
  for (const Tick& t : ticks.ticks) {
    if (t.show_label) w = std::max(w, canvas.text_extents(t.label, style).width);
  }
  return w;
}

double label_height(Canvas& canvas) {
  return canvas.text_extents("10<sup>−8</sup>", tick_style(HAlign::kLeft, VAlign::kTop)).height;
}

void draw_grid(Canvas& canvas, const PlotFrame& f) {
  const Stroke major{kTheme.grid, kTheme.grid_width, {}};
  const Stroke minor{kTheme.minor_grid, kTheme.minor_grid_width, {}};
  const auto skip_edge = [](double u) { return !(u > 1e-6 && u < 1.0 - 1e-6); };
  const auto pass = [&](bool majors) {
    for (const Tick& t : f.x_ticks.ticks) {
      if (t.major != majors || (!t.major && f.x.kind() != ScaleKind::kLog10)) continue;
      const double u = f.x.to_unit(t.value);
      if (skip_edge(u)) continue;
      const double px = f.area.x + u * f.area.width;
      canvas.line({px, f.area.y}, {px, f.area.bottom()}, majors ? major : minor);
    }
    for (const Tick& t : f.y_ticks.ticks) {
      if (t.major != majors || (!t.major && f.y.kind() != ScaleKind::kLog10)) continue;
      const double u = f.y.to_unit(t.value);
      if (skip_edge(u)) continue;
      const double py = f.area.bottom() - u * f.area.height;
      canvas.line({f.area.x, py}, {f.area.right(), py}, majors ? major : minor);
    }
  };
  pass(false);
  pass(true);
}

void draw_axes(
    Canvas& canvas, const PlotFrame& f, bool x_labels, bool y_labels, double x_label_offset) {
  const Stroke tick_stroke{kTheme.frame, kTheme.frame_width, {}};
  const double gap = 2.0;
  double last_right = -1e300;
  for (const Tick& t : f.x_ticks.ticks) {
    const double u = f.x.to_unit(t.value);
    if (!(u >= -1e-9 && u <= 1.0 + 1e-9)) continue;
    const double px = f.area.x + u * f.area.width;
    const double len = t.major ? kTheme.tick_length : kTheme.minor_tick_length;
    canvas.line({px, f.area.bottom()}, {px, f.area.bottom() + len}, tick_stroke);
    if (!x_labels || !t.show_label) continue;
    const TextStyle style = tick_style(HAlign::kCenter, VAlign::kTop);
    const double w = canvas.text_extents(t.label, style).width;
    // Labels that would touch their left neighbour are dropped, never overprinted.
    if (px - w / 2.0 < last_right + 4.0) continue;
    canvas.text({px, f.area.bottom() + x_label_offset + kTheme.tick_length + gap}, t.label, style);
    last_right = px + w / 2.0;
  }
  double last_top = 1e300;
  const double h = label_height(canvas);
  std::vector<const Tick*> y_sorted;
  for (const Tick& t : f.y_ticks.ticks) y_sorted.push_back(&t);
  // Walk from the bottom of the page upward, whatever the axis direction.
  std::sort(y_sorted.begin(), y_sorted.end(), [&](const Tick* a, const Tick* b) {
    return f.y.to_unit(a->value) < f.y.to_unit(b->value);
  });
  for (const Tick* t : y_sorted) {
    const double u = f.y.to_unit(t->value);
    if (!(u >= -1e-9 && u <= 1.0 + 1e-9)) continue;
    const double py = f.area.bottom() - u * f.area.height;
    const double len = t->major ? kTheme.tick_length : kTheme.minor_tick_length;
    canvas.line({f.area.x - len, py}, {f.area.x, py}, tick_stroke);
    if (!y_labels || !t->show_label) continue;
    if (py + h / 2.0 > last_top - 1.0) continue;
    canvas.text({f.area.x - kTheme.tick_length - gap - 1.0, py}, t->label,
                tick_style(HAlign::kRight, VAlign::kMiddle));
    last_top = py - h / 2.0;
  }
  canvas.stroke_rect(f.area, {kTheme.frame, kTheme.frame_width, {}});
  if (y_labels && f.y_ticks.exponent != 0) {
    canvas.text({f.area.x, f.area.y - 2.0}, format_multiplier(f.y_ticks.exponent),
                tick_style(HAlign::kLeft, VAlign::kBottom));
  }
  if (x_labels && f.x_ticks.exponent != 0) {
    canvas.text(
        {f.area.right(), f.area.bottom() + x_label_offset + kTheme.tick_length + gap + h + 1.0},
        format_multiplier(f.x_ticks.exponent), tick_style(HAlign::kRight, VAlign::kTop));
  }
}

void draw_x_label(Canvas& canvas, const PlotFrame& f, const std::string& markup, double y) {
  TextStyle s;
  s.size_pt = kTheme.label_pt;
  s.colour = kTheme.text;
  s.halign = HAlign::kCenter;
  s.valign = VAlign::kTop;
  canvas.text({f.area.x + f.area.width / 2.0, y}, markup, s);
}

void draw_y_label(Canvas& canvas, const PlotFrame& f, const std::string& markup, double x) {
  TextStyle s;
  s.size_pt = kTheme.label_pt;
  s.colour = kTheme.text;
  s.halign = HAlign::kCenter;
  s.valign = VAlign::kTop;
  s.rotation_deg = 90.0;
  canvas.text({x, f.area.y + f.area.height / 2.0}, markup, s);
}

Stroke series_stroke(const Series& s, int index) {
  return {kTheme.series_colour(s.colour >= 0 ? s.colour : index),
          s.line_width > 0.0 ? s.line_width : kTheme.series_width, s.dash};
}

void draw_series(Canvas& canvas, const PlotFrame& f, const Series& s, int index) {
  const Stroke stroke = series_stroke(s, index);
  const bool lines = s.style != SeriesStyle::kMarkers;
  const bool markers = s.style != SeriesStyle::kLine;
  if (lines) {
    canvas.push_clip(f.area);
    for_each_piece(f, s, [&](const std::vector<Point>& run) {
      if (run.size() == 1 && !markers) {
        // A lone valid point between gaps would otherwise vanish.
        canvas.circle_path(run.front(), stroke.width * 1.2);
        canvas.fill(stroke.colour);
      } else {
        canvas.polyline(run, stroke);
      }
    });
    canvas.pop_clip();
  }
  if (markers) {
    const double m = kTheme.marker_size;
    canvas.push_clip({f.area.x - m, f.area.y - m, f.area.width + 2 * m, f.area.height + 2 * m});
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      const Point u = unit_of(f, s.x[i], s.y[i]);
      if (!finite(u) || u.x < -0.01 || u.x > 1.01 || u.y < -0.01 || u.y > 1.01) continue;
      canvas.marker(s.marker, unit_to_canvas(f, u), m, stroke.colour, s.filled_markers,
                    kTheme.marker_line_width);
    }
    canvas.pop_clip();
  }
}

void sample_series(const PlotFrame& f, const Series& s, std::vector<Point>& out) {
  constexpr double kStep = 3.0;
  const auto keep = [&](Point p) {
    if (f.area.contains(p)) out.push_back(p);
  };
  if (s.style != SeriesStyle::kMarkers) {
    for_each_piece(f, s, [&](const std::vector<Point>& run) {
      keep(run.front());
      for (std::size_t i = 1; i < run.size(); ++i) {
        const Point a = run[i - 1];
        const Point b = run[i];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        // At most 2000 samples a segment; clamped as a double first, so a non-finite length
        // cannot reach the integer conversion.
        const double pieces = std::floor(len / kStep) + 1.0;
        const int n = pieces >= 1.0 ? static_cast<int>(std::min(pieces, 2000.0)) : 1;
        for (int k = 1; k <= n; ++k) {
          const double t = static_cast<double>(k) / n;
          keep({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
      }
    });
  }
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Point p = f.to_canvas(s.x[i], s.y[i]);
    if (finite(p)) keep(p);
  }
}

}  // namespace rotor::plot
