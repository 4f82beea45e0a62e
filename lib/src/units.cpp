#include "rotor/units.hpp"

namespace rotor {

std::string_view to_string(UnitSystem units) { return units == UnitSystem::kUS ? "US" : "SI"; }

std::optional<UnitSystem> unit_system_from_string(std::string_view text) {
  if (text == "US") return UnitSystem::kUS;
  if (text == "SI") return UnitSystem::kSI;
  return std::nullopt;
}

namespace {

struct UnitNameRow {
  Quantity quantity;
  std::string_view us_plain, us_display, si_plain, si_display;
};

// US customary as the thesis uses it (mass in lbf s^2/in, unbalance in oz in of weight); SI.
constexpr UnitNameRow kUnitNames[] = {
    {Quantity::kLength, "in", "in", "m", "m"},
    {Quantity::kForce, "lbf", "lbf", "N", "N"},
    {Quantity::kStiffness, "lbf/in", "lbf/in", "N/m", "N/m"},
    {Quantity::kDamping, "lbf*s/in", "lbf·s/in", "N*s/m", "N·s/m"},
    {Quantity::kMass, "lbf*s^2/in", "lbf·s²/in", "kg", "kg"},
    {Quantity::kInertia, "lbf*in*s^2", "lbf·in·s²", "kg*m^2", "kg·m²"},
    {Quantity::kUnbalance, "oz*in", "oz·in", "kg*m", "kg·m"},
    {Quantity::kPressure, "psi", "psi", "Pa", "Pa"},
    {Quantity::kMassDensity, "lbf*s^2/in^4", "lbf·s²/in⁴", "kg/m^3", "kg/m³"},
};

}  // namespace

std::string_view unit_name(Quantity quantity, UnitSystem system, UnitSpelling spelling) {
  for (const UnitNameRow& row : kUnitNames) {
    if (row.quantity != quantity) continue;
    const bool display = spelling == UnitSpelling::kDisplay;
    if (system == UnitSystem::kUS) return display ? row.us_display : row.us_plain;
    return display ? row.si_display : row.si_plain;
  }
  return {};  // unreachable: every Quantity has a row (units_test.cpp)
}

UnitFactors unit_factors(UnitSystem system, std::optional<double> gravity) {
  UnitFactors f;
  f.system = system;
  if (system == UnitSystem::kUS) {
    f.length = 0.0254;                    // in -> m (exact)
    f.force = 4.4482216152605;            // lbf -> N (exact by definition of lbf)
    f.mass = f.force / f.length;          // lbf s^2/in -> kg
    f.gravity = gravity.value_or(386.4);  // thesis Fortran listing (appendix E)
    // oz in of weight-unbalance: /16 -> lbf in, /g -> lbf s^2 (= mass x length), -> kg m.
    f.unbalance_to_si = 1.0 / 16.0 / f.gravity * f.mass * f.length;
  } else {
    f.gravity = gravity.value_or(9.80665);
    f.unbalance_to_si = 1.0;
  }
  return f;
}

}  // namespace rotor
