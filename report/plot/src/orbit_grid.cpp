#include "rotor/plot/orbit_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotor/plot/theme.hpp"
#include "rotor/plot/ticks.hpp"

namespace rotor::plot {
namespace {

constexpr int kOrbitSamples = 144;
constexpr double kCellGap = 8.0;

Point orbit_at(const OrbitPanel& p, double theta) {
  const std::complex<double> e = std::polar(1.0, theta);
  return {(p.x * e).real(), (p.y * e).real()};
}

// d/dtheta of the orbit: the direction of travel.
Point velocity_at(const OrbitPanel& p, double theta) {
  const std::complex<double> e = std::complex<double>(0.0, 1.0) * std::polar(1.0, theta);
  return {(p.x * e).real(), (p.y * e).real()};
}

bool drawable(const OrbitPanel& p) {
  return std::isfinite(p.x.real()) && std::isfinite(p.x.imag()) && std::isfinite(p.y.real()) &&
         std::isfinite(p.y.imag());
}

// Rounds up to 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 x 10^e: finer than 1-2-5 so the largest orbit
// fills most of its panel.
double round_up_fine(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0}) {
    if (v <= m * p * (1.0 + 1e-9)) return m * p;
  }
  return 10.0 * p;
}

Colour whirl_colour(Whirl w) {
  switch (w) {
    case Whirl::kForward:
      return kTheme.series_colour(0);
    case Whirl::kBackward:
      return kTheme.series_colour(1);
    case Whirl::kStraight:
      break;
  }
  return kTheme.series_colour(6);
}

TextStyle text_style(double size, HAlign h, VAlign v) {
  TextStyle t;
  t.size_pt = size;
  t.colour = kTheme.text;
  t.halign = h;
  t.valign = v;
  return t;
}

}  // namespace

Whirl whirl_direction(std::complex<double> x, std::complex<double> y) {
  // x y' - y x' = w |X||Y| sin(arg X - arg Y) = w Im(X conj(Y)): positive is counter-clockwise.
  const double s = (x * std::conj(y)).imag();
  const double scale = std::abs(x) * std::abs(y);
  if (!(scale > 0.0) || std::abs(s) <= 1e-9 * scale) return Whirl::kStraight;
  return s > 0.0 ? Whirl::kForward : Whirl::kBackward;
}

namespace {

// The largest |x| or |y| of the orbit of `p`, 0 when it cannot be drawn.
double orbit_reach(const OrbitPanel& p) {
  double r = 0.0;
  if (!drawable(p)) return r;
  for (int i = 0; i < kOrbitSamples; ++i) {
    const Point q = orbit_at(p, 2.0 * std::numbers::pi * i / kOrbitSamples);
    r = std::max({r, std::abs(q.x), std::abs(q.y)});
  }
  return r;
}

double view_extent(double reach) {
  if (!(reach > 0.0) || !std::isfinite(reach)) return 1.0;
  return round_up_fine(reach * 1.05);
}

}  // namespace

double orbit_grid_extent(const OrbitGrid& grid) {
  double r = 0.0;
  for (const OrbitPanel& p : grid.panels) r = std::max(r, orbit_reach(p));
  return view_extent(r);
}

double orbit_panel_extent(const OrbitPanel& panel) { return view_extent(orbit_reach(panel)); }

void draw(const OrbitGrid& grid, Canvas& canvas, double width, double height) {
  const double m = kTheme.outer_margin;
  double top = m;
  if (!grid.title.empty()) {
    TextStyle ts = text_style(kTheme.title_pt, HAlign::kCenter, VAlign::kTop);
    ts.bold = true;
    canvas.text({width / 2.0, top}, grid.title, ts);
    top += canvas.text_extents(grid.title, ts).height + kTheme.gap;
  }
  const TextStyle label_style = text_style(kTheme.annotation_pt, HAlign::kCenter, VAlign::kBottom);
  const double label_h = canvas.text_extents("Ag", label_style).height;
  const double note_h = label_h + 2.0 * kTheme.gap;
  const double avail_w = width - 2.0 * m;
  const double avail_h = height - top - m - note_h;

  const int n = std::max<int>(1, static_cast<int>(grid.panels.size()));
  int columns = grid.columns;
  if (columns <= 0) {
    double best_side = -1.0;
    for (int c = 1; c <= n; ++c) {
      const int rows = (n + c - 1) / c;
      const double side = std::min(avail_w / c - kCellGap, avail_h / rows - label_h - kCellGap);
      if (side > best_side + 1e-9) {
        best_side = side;
        columns = c;
      }
    }
  }
  columns = std::clamp(columns, 1, n);
  const int rows = (n + columns - 1) / columns;
  const double side = std::max(
      10.0, std::min(avail_w / columns - kCellGap, avail_h / rows - label_h - kCellGap - 2.0));
  const double cell_w = side + kCellGap;
  const double cell_h = side + label_h + 2.0 + kCellGap;
  const double x0 = m + (avail_w - cell_w * columns) / 2.0 + kCellGap / 2.0;

  const double extent = orbit_grid_extent(grid);
  const double grid_k = side / 2.0 / extent;  // points per displacement unit
  const Stroke frame{kTheme.grid.tint(-0.3), 0.5, {}};
  const Stroke cross{kTheme.grid.tint(-0.15), 0.5, {}};

  for (int i = 0; i < static_cast<int>(grid.panels.size()); ++i) {
    const OrbitPanel& p = grid.panels[static_cast<std::size_t>(i)];
    const double cx0 = x0 + (i % columns) * cell_w;
    const double cy0 = top + (i / columns) * cell_h;
    canvas.text({cx0 + side / 2.0, cy0 + label_h}, p.label,
                canvas.fitted(p.label, label_style, cell_w - 2.0));
    const Rect box{cx0, cy0 + label_h + 2.0, side, side};
    const Point c{box.x + side / 2.0, box.y + side / 2.0};
    canvas.stroke_rect(box, frame);
    canvas.line({box.x, c.y}, {box.right(), c.y}, cross);
    canvas.line({c.x, box.y}, {c.x, box.bottom()}, cross);
    if (!drawable(p)) {
      TextStyle ts = text_style(kTheme.annotation_pt, HAlign::kCenter, VAlign::kMiddle);
      ts.colour = kTheme.muted;
      canvas.text(c, "no data", ts);
      continue;
    }
    const double panel_extent = grid.own_scales ? orbit_panel_extent(p) : extent;
    const double k = side / 2.0 / panel_extent;
    if (grid.own_scales) {
      TextStyle ts = text_style(kTheme.annotation_pt - 1.0, HAlign::kLeft, VAlign::kBottom);
      ts.colour = kTheme.muted;
      canvas.text(
          {box.x + 3.0, box.bottom() - 2.0},
          fmt::format("±{} {}", format_linear(panel_extent, panel_extent / 100.0), grid.unit), ts);
    }
    const Whirl w = whirl_direction(p.x, p.y);
    const Colour colour = whirl_colour(w);
    const auto to_canvas = [&](Point q) { return Point{c.x + q.x * k, c.y - q.y * k}; };
    std::vector<Point> path;
    path.reserve(kOrbitSamples + 1);
    for (int s = 0; s <= kOrbitSamples; ++s) {
      path.push_back(to_canvas(orbit_at(p, 2.0 * std::numbers::pi * s / kOrbitSamples)));
    }
    canvas.push_clip(box);
    canvas.polyline(path, {colour, kTheme.series_width, {}});
    // The arrow a quarter period after the keyphasor mark, so the two never coincide.
    const double theta = std::numbers::pi / 2.0;
    const Point v = velocity_at(p, theta);
    const Point tip = to_canvas(orbit_at(p, theta));
    // A straight orbit goes back and forth: an arrow would claim a sense it does not have.
    if (w != Whirl::kStraight && std::hypot(v.x, v.y) * k > 0.5) {
      const Point dir{v.x, -v.y};
      const double n_dir = std::hypot(dir.x, dir.y);
      const Point ahead{tip.x + dir.x / n_dir * 3.0, tip.y + dir.y / n_dir * 3.0};
      canvas.arrow_head(ahead, dir, 7.0, 3.2, colour);
    }
    canvas.circle_path(to_canvas(orbit_at(p, 0.0)), 2.4);
    canvas.fill(kTheme.text);
    canvas.pop_clip();
  }

  // The common scale, the keyphasor and the colour key in one line under the grid.
  const double y = top + rows * cell_h + kTheme.gap;
  const double bar = nice_num(extent / 2.0, true);
  const double bar_pt = grid.own_scales ? 0.0 : bar * grid_k;
  const TextStyle note = text_style(kTheme.annotation_pt, HAlign::kLeft, VAlign::kMiddle);
  const std::string bar_label =
      grid.own_scales ? fmt::format("own scale per panel (±{}, lower left)", grid.unit)
                      : fmt::format("{} {}; panels ±{} {}", format_linear(bar, bar / 10.0),
                                    grid.unit, format_linear(extent, extent / 100.0), grid.unit);
  const std::string dot_label = "t = 0 (keyphasor)";
  const std::string fwd_label = "forward whirl";
  const std::string bwd_label = "backward whirl";
  const double w_total = (grid.own_scales ? 0.0 : bar_pt + 4.0) +
                         canvas.text_extents(bar_label, note).width + 16.0 + 8.0 +
                         canvas.text_extents(dot_label, note).width + 16.0 + 16.0 +
                         canvas.text_extents(fwd_label, note).width + 10.0 + 16.0 +
                         canvas.text_extents(bwd_label, note).width;
  double x = std::max(m, (width - w_total) / 2.0);
  const Stroke bar_stroke{kTheme.text, 1.0, {}};
  if (!grid.own_scales) {
    canvas.line({x, y}, {x + bar_pt, y}, bar_stroke);
    canvas.line({x, y - 3.0}, {x, y + 3.0}, bar_stroke);
    canvas.line({x + bar_pt, y - 3.0}, {x + bar_pt, y + 3.0}, bar_stroke);
    x += bar_pt + 4.0;
  }
  canvas.text({x, y}, bar_label, note);
  x += canvas.text_extents(bar_label, note).width + 16.0;
  canvas.circle_path({x + 2.4, y}, 2.4);
  canvas.fill(kTheme.text);
  x += 8.0;
  canvas.text({x, y}, dot_label, note);
  x += canvas.text_extents(dot_label, note).width + 16.0;
  canvas.line({x, y}, {x + 14.0, y}, {whirl_colour(Whirl::kForward), kTheme.series_width, {}});
  x += 16.0;
  canvas.text({x, y}, fwd_label, note);
  x += canvas.text_extents(fwd_label, note).width + 10.0;
  canvas.line({x, y}, {x + 14.0, y}, {whirl_colour(Whirl::kBackward), kTheme.series_width, {}});
  x += 16.0;
  canvas.text({x, y}, bwd_label, note);
}

}  // namespace rotor::plot
