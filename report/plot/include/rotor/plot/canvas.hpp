#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "rotor/plot/colour.hpp"

namespace rotor::plot {

// Canvas coordinates are points (1/72 inch) with the origin at the top-left and y growing
// downward, whatever the output device.
struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Rect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;

  double right() const { return x + width; }
  double bottom() const { return y + height; }
  bool contains(Point p) const { return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom(); }
};

struct Stroke {
  Colour colour{};
  double width = 1.0;
  // On/off lengths in points; empty for a solid line.
  std::vector<double> dash{};
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

// How `Canvas::text` places a string: the anchor point is at the given alignment of the text's
// logical box, and the box is rotated by `rotation_deg` about that point (positive is
// counter-clockwise on the page, so 90 reads bottom to top, as a y-axis label).
struct TextStyle {
  double size_pt = 9.0;
  bool bold = false;
  bool italic = false;
  Colour colour{};
  HAlign halign = HAlign::kLeft;
  VAlign valign = VAlign::kBaseline;
  double rotation_deg = 0.0;
};

// Unrotated logical size of a laid-out string.
struct Extents {
  double width = 0.0;
  double height = 0.0;
};

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kCross, kPlus };

// The few primitives figures need, so figure code is independent of Cairo and testable with a
// recording canvas. Paths are built with move_to/line_to/curve_to/close_path and consumed by
// stroke or fill. Text is Pango markup; invalid markup is drawn as plain text, never dropped.
class Canvas {
 public:
  virtual ~Canvas() = default;

  virtual void move_to(Point p) = 0;
  virtual void line_to(Point p) = 0;
  virtual void curve_to(Point c1, Point c2, Point end) = 0;
  virtual void close_path() = 0;
  virtual void stroke(const Stroke& stroke) = 0;
  virtual void fill(const Colour& colour) = 0;

  // Clips later drawing to `r` (intersected with any current clip) until the matching pop.
  virtual void push_clip(const Rect& r) = 0;
  virtual void pop_clip() = 0;

  virtual void text(Point anchor, std::string_view markup, const TextStyle& style) = 0;
  virtual Extents text_extents(std::string_view markup, const TextStyle& style) = 0;

  // The helpers below only compose the primitives.

  // `style` with its size reduced (down to 60 %, at least 5 pt) until `markup` is at most
  // `max_width` wide: panel titles of a dense grid stay inside their panel instead of running into
  // the next one.
  TextStyle fitted(std::string_view markup, TextStyle style, double max_width);

  // Strokes consecutive points as one path; fewer than two points draw nothing.
  void polyline(std::span<const Point> points, const Stroke& stroke);
  void line(Point a, Point b, const Stroke& stroke);
  void rectangle_path(const Rect& r);
  void fill_rect(const Rect& r, const Colour& colour);
  void stroke_rect(const Rect& r, const Stroke& stroke);
  // Axis-aligned ellipse as four Bezier quarters (error < 0.03 % of the radius).
  void ellipse_path(Point centre, double rx, double ry);
  void circle_path(Point centre, double radius) { ellipse_path(centre, radius, radius); }
  // A filled triangular head whose tip is at `tip`, pointing along `direction` (any length).
  void arrow_head(Point tip, Point direction, double length, double half_width, const Colour& c);
  // A line from `from` to `to` ending in an arrow head.
  void arrow(Point from, Point to, const Stroke& stroke, double head_length = 6.0);
  // A plot marker of overall size `size` centred on `centre`; open markers are filled with
  // white so grid lines do not show through.
  void marker(MarkerShape shape,
              Point centre,
              double size,
              const Colour& colour,
              bool filled,
              double line_width);
};

}  // namespace rotor::plot
