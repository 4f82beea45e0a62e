#pragma once
// A figure ready to be written: what to draw, at what size, under which file name.
#include <filesystem>
#include <string>

#include "rotor/plot/figure.hpp"

namespace rotor::figures {

// Pixel size of the PNG at `dpi`; the SVG gets the same size in points (width_px * 72 / dpi).
// The default is a 16 cm wide figure at 150 dpi, the width of a printed report page.
struct FigureSize {
  int width_px = 945;
  int height_px = 560;
  double dpi = 150.0;

  double width_pt() const { return width_px * 72.0 / dpi; }
  double height_pt() const { return height_px * 72.0 / dpi; }
};

struct FigureFile {
  std::string stem;  // file name without extension: [A-Za-z0-9_.-]
  plot::Figure figure;
  FigureSize size{};
};

// Renders `file` as DIR/stem.png and DIR/stem.svg (byte-identical on every run; rotor::plot
// guarantees it) and returns the SVG text written, for a report that embeds its figures. Throws
// std::runtime_error on I/O failure.
std::string write_figure(const FigureFile& file, const std::filesystem::path& dir);

}  // namespace rotor::figures
