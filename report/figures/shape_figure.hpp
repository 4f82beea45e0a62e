#pragma once
// Mode shapes and deflected shapes along the rotor with its outline under them (thesis Figs. 14
// and 24).
#include <complex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rotor/analysis/deflected_shape.hpp"
#include "rotor/case.hpp"
#include "rotor/plot/shape_panels.hpp"

namespace rotor::figures {

// A displacement curve along the rotor: z in the case's length unit, values as plotted.
struct ShapeCurve {
  std::string label;  // plain text (escaped here)
  std::vector<double> z;
  std::vector<double> value;
  int colour = -1;
  std::vector<double> dash{};
};

struct ShapePanelData {
  std::string title;  // plain text (escaped here)
  std::vector<ShapeCurve> curves;
};

// The x displacement of `shape` as a real curve normalized to a largest |value| of 1: the
// component in phase with the point of largest |x| (for a mode shape at a critical speed the
// whole shape is in phase, so this is the mode shape; the sign makes that point positive).
ShapeCurve normalized_x_curve(const DeflectedShape& shape, double to_case_length);

// Panels in `columns` columns over the outline of `c`; `y_label` names what the curves are
// normalized by (short: it runs along one panel).
plot::ShapePanels shape_panels(const Case& c,
                               std::span<const ShapePanelData> panels,
                               int columns,
                               std::string_view y_label = "x / max |x|");

}  // namespace rotor::figures
