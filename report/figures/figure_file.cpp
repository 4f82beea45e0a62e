#include "figures/figure_file.hpp"

#include "rotor/plot/cairo_canvas.hpp"

namespace rotor::figures {

std::string write_figure(const FigureFile& file, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  plot::render_png(file.figure, dir / (file.stem + ".png"), file.size.width_px, file.size.height_px,
                   file.size.dpi);
  return plot::render_svg(file.figure, dir / (file.stem + ".svg"), file.size.width_pt(),
                          file.size.height_pt());
}

}  // namespace rotor::figures
