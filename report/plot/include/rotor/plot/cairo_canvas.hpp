#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "rotor/plot/canvas.hpp"
#include "rotor/plot/figure.hpp"

using cairo_t = struct _cairo;

namespace rotor::plot {

// A Canvas drawing through Cairo and PangoCairo into a caller-owned cairo_t whose user units
// are points. Text uses the theme's font family by name, unhinted with unhinted metrics, so
// layout is the same at any resolution and on any machine with the font installed.
class CairoCanvas final : public Canvas {
 public:
  explicit CairoCanvas(cairo_t* cr);
  ~CairoCanvas() override;
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  void move_to(Point p) override;
  void line_to(Point p) override;
  void curve_to(Point c1, Point c2, Point end) override;
  void close_path() override;
  void stroke(const Stroke& stroke) override;
  void fill(const Colour& colour) override;
  void push_clip(const Rect& r) override;
  void pop_clip() override;
  void text(Point anchor, std::string_view markup, const TextStyle& style) override;
  Extents text_extents(std::string_view markup, const TextStyle& style) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_{};
};

// Writes `figure` as a PNG of exactly width_px x height_px pixels; `dpi` sets how many pixels
// a point takes (the figure is laid out on width_px * 72 / dpi points). The file is written
// next to `path` under a temporary name and renamed into place, so readers never see a
// partial file. Output depends only on the arguments (no timestamps). Throws
// std::runtime_error naming the path on any I/O failure and std::invalid_argument on
// non-positive sizes.
void render_png(const Figure& figure,
                const std::filesystem::path& path,
                int width_px,
                int height_px,
                double dpi = 150.0);

// Writes `figure` as SVG with width/height attributes of width_pt x height_pt points. Cairo's
// per-process surface ids are renumbered from 1, so the same figure gives identical bytes in
// any run. Same failure contract as render_png. Returns the SVG text written (a report embeds it).
std::string render_svg(const Figure& figure,
                       const std::filesystem::path& path,
                       double width_pt,
                       double height_pt);

}  // namespace rotor::plot
