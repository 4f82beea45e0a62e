#include "rotor/plot/canvas.hpp"

#include <cmath>

namespace rotor::plot {

void Canvas::polyline(std::span<const Point> points, const Stroke& s) {
  if (points.size() < 2) return;
  move_to(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) line_to(points[i]);
  stroke(s);
}

void Canvas::line(Point a, Point b, const Stroke& s) {
  move_to(a);
  line_to(b);
  stroke(s);
}

void Canvas::rectangle_path(const Rect& r) {
  move_to({r.x, r.y});
  line_to({r.right(), r.y});
  line_to({r.right(), r.bottom()});
  line_to({r.x, r.bottom()});
  close_path();
}

void Canvas::fill_rect(const Rect& r, const Colour& colour) {
  rectangle_path(r);
  fill(colour);
}

void Canvas::stroke_rect(const Rect& r, const Stroke& s) {
  rectangle_path(r);
  stroke(s);
}

void Canvas::ellipse_path(Point c, double rx, double ry) {
  // Control-point distance for a quarter circle.
  constexpr double kKappa = 0.5522847498307936;
  const double kx = rx * kKappa;
  const double ky = ry * kKappa;
  move_to({c.x + rx, c.y});
  curve_to({c.x + rx, c.y + ky}, {c.x + kx, c.y + ry}, {c.x, c.y + ry});
  curve_to({c.x - kx, c.y + ry}, {c.x - rx, c.y + ky}, {c.x - rx, c.y});
  curve_to({c.x - rx, c.y - ky}, {c.x - kx, c.y - ry}, {c.x, c.y - ry});
  curve_to({c.x + kx, c.y - ry}, {c.x + rx, c.y - ky}, {c.x + rx, c.y});
  close_path();
}

void Canvas::arrow_head(
    Point tip, Point direction, double length, double half_width, const Colour& c) {
  const double n = std::hypot(direction.x, direction.y);
  if (!(n > 0.0) || !std::isfinite(n)) return;
  const double ux = direction.x / n;
  const double uy = direction.y / n;
  const Point base{tip.x - ux * length, tip.y - uy * length};
  move_to(tip);
  line_to({base.x - uy * half_width, base.y + ux * half_width});
  line_to({base.x + uy * half_width, base.y - ux * half_width});
  close_path();
  fill(c);
}

void Canvas::arrow(Point from, Point to, const Stroke& s, double head_length) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double n = std::hypot(dx, dy);
  if (!(n > 0.0)) return;
  // Stop the shaft inside the head so its square end does not poke past the tip.
  const double shaft = std::max(0.0, n - head_length * 0.6);
  line(from, {from.x + dx / n * shaft, from.y + dy / n * shaft}, s);
  arrow_head(to, {dx, dy}, head_length, head_length * 0.38, s.colour);
}

void Canvas::marker(
    MarkerShape shape, Point c, double size, const Colour& colour, bool filled, double line_width) {
  const double h = size / 2.0;
  const Stroke outline{colour, line_width, {}};
  const Colour inside = filled ? colour : Colour::hex(0xffffff);
  const auto paint = [&](auto&& path) {
    path();
    fill(inside);
    path();
    stroke(outline);
  };
  switch (shape) {
    case MarkerShape::kCircle:
      paint([&] { circle_path(c, h); });
      break;
    case MarkerShape::kSquare:
      paint([&] { rectangle_path({c.x - h * 0.9, c.y - h * 0.9, h * 1.8, h * 1.8}); });
      break;
    case MarkerShape::kTriangle:
      paint([&] {
        move_to({c.x, c.y - h * 1.1});
        line_to({c.x + h, c.y + h * 0.7});
        line_to({c.x - h, c.y + h * 0.7});
        close_path();
      });
      break;
    case MarkerShape::kDiamond:
      paint([&] {
        move_to({c.x, c.y - h * 1.15});
        line_to({c.x + h * 0.85, c.y});
        line_to({c.x, c.y + h * 1.15});
        line_to({c.x - h * 0.85, c.y});
        close_path();
      });
      break;
    case MarkerShape::kCross:
      line({c.x - h * 0.8, c.y - h * 0.8}, {c.x + h * 0.8, c.y + h * 0.8}, outline);
      line({c.x - h * 0.8, c.y + h * 0.8}, {c.x + h * 0.8, c.y - h * 0.8}, outline);
      break;
    case MarkerShape::kPlus:
      line({c.x - h, c.y}, {c.x + h, c.y}, outline);
      line({c.x, c.y - h}, {c.x, c.y + h}, outline);
      break;
  }
}

TextStyle Canvas::fitted(std::string_view markup, TextStyle style, double max_width) {
  const double floor_pt = std::max(5.0, 0.6 * style.size_pt);
  while (style.size_pt > floor_pt && text_extents(markup, style).width > max_width)
    style.size_pt = std::max(floor_pt, style.size_pt - 0.5);
  return style;
}

}  // namespace rotor::plot
