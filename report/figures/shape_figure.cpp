#include "figures/shape_figure.hpp"

#include <fmt/format.h>

#include <cmath>

#include "figures/labels.hpp"
#include "figures/rotor_drawing.hpp"

namespace rotor::figures {

ShapeCurve normalized_x_curve(const DeflectedShape& shape, double to_case_length) {
  ShapeCurve curve;
  std::size_t largest = 0;
  for (std::size_t i = 0; i < shape.x.size(); ++i)
    if (std::abs(shape.x[i]) > std::abs(shape.x[largest])) largest = i;
  if (shape.x.empty() || std::abs(shape.x[largest]) == 0.0) return curve;
  // Project on the phase of the largest displacement and scale it to +1.
  const std::complex<double> reference = std::conj(shape.x[largest]) / std::norm(shape.x[largest]);
  for (std::size_t i = 0; i < shape.x.size(); ++i) {
    curve.z.push_back(shape.z[i] * to_case_length);
    curve.value.push_back((shape.x[i] * reference).real());
  }
  return curve;
}

plot::ShapePanels shape_panels(const Case& c,
                               std::span<const ShapePanelData> panels,
                               int columns,
                               std::string_view y_label) {
  plot::ShapePanels figure;
  figure.outline = rotor_outline(c);
  figure.columns = columns;
  figure.z_axis = {fmt::format("Axial position ({})", c.units.length_name())};
  // Short: the label runs along one panel, which may be only a few centimetres high.
  figure.y_axis = {markup(y_label), plot::ScaleKind::kLinear, plot::Domain{-1.15, 1.15}};
  for (const ShapePanelData& data : panels) {
    plot::ShapePanel panel;
    panel.title = markup(data.title);
    int index = 0;
    for (const ShapeCurve& curve : data.curves) {
      plot::Series s;
      s.label = markup(curve.label);
      s.x = curve.z;
      s.y = curve.value;
      s.colour = curve.colour >= 0 ? curve.colour : index;
      s.dash = curve.dash;
      panel.series.push_back(std::move(s));
      ++index;
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

}  // namespace rotor::figures
