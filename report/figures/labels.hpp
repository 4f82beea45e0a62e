#pragma once
// Text the figure builders put on figures: case text made safe for Pango markup, numbers and
// quantities in the case's units.
#include <string>
#include <string_view>

#include "rotor/units.hpp"

namespace rotor::figures {

// Case text (titles, names) as Pango markup showing it literally (plot::escape_markup).
std::string markup(std::string_view text);

// A number for a label with `significant` digits, trailing zeros trimmed, no exponent for
// values between 1e-3 and 1e6 ("25", "15.32", "0.0125", "1.27e-05").
std::string number_text(double value, int significant = 4);

// The unbalance unit of a case: "oz·in" (US) or "kg·m" (SI).
std::string_view unbalance_unit(const UnitFactors& units);
// Stiffness and damping units: "lbf/in", "lbf·s/in" (US) or "N/m", "N·s/m" (SI).
std::string_view stiffness_unit(const UnitFactors& units);
std::string_view damping_unit(const UnitFactors& units);

// The unit vibration amplitudes are read in, by the field's custom (API 684 quotes µm for SI
// machines and mils for US ones): its name and how many of it make a metre.
struct VibrationUnit {
  std::string_view name;
  double per_metre = 1.0;
};
// µm (1e6 per m) for SI cases, mils (0.001 in = 25.4 µm exactly) for US ones.
VibrationUnit vibration_unit(const UnitFactors& units);

}  // namespace rotor::figures
