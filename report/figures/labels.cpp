#include "figures/labels.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rotor/plot/markup.hpp"

namespace rotor::figures {

std::string markup(std::string_view text) { return plot::escape_markup(text); }

std::string number_text(double value, int significant) {
  if (!std::isfinite(value)) return "–";
  if (value == 0.0) return "0";
  const double magnitude = std::abs(value);
  if (magnitude >= 1e-3 && magnitude < 1e6) {
    const int digits_before = static_cast<int>(std::floor(std::log10(magnitude))) + 1;
    const int decimals = std::max(0, significant - digits_before);
    std::string text = fmt::format("{:.{}f}", value, decimals);
    if (text.find('.') != std::string::npos) {
      while (text.back() == '0') text.pop_back();
      if (text.back() == '.') text.pop_back();
    }
    return text;
  }
  return fmt::format("{:.{}g}", value, significant);
}

std::string_view unbalance_unit(const UnitFactors& units) {
  return unit_name(Quantity::kUnbalance, units.system, UnitSpelling::kDisplay);
}
std::string_view stiffness_unit(const UnitFactors& units) {
  return unit_name(Quantity::kStiffness, units.system, UnitSpelling::kDisplay);
}
std::string_view damping_unit(const UnitFactors& units) {
  return unit_name(Quantity::kDamping, units.system, UnitSpelling::kDisplay);
}

VibrationUnit vibration_unit(const UnitFactors& units) {
  if (units.system == UnitSystem::kUS) return {"mils", 1.0 / 25.4e-6};
  return {"µm", 1e6};
}

}  // namespace rotor::figures
