#pragma once
// Unit systems of case files. Inside the library everything is SI (m, kg, s, N, rad); case files
// and result files use the case's units and are converted only at the edges.
#include <optional>
#include <string>
#include <string_view>

namespace rotor {

enum class UnitSystem { kUS, kSI };

std::string_view to_string(UnitSystem units);
std::optional<UnitSystem> unit_system_from_string(std::string_view text);

// The physical quantities whose unit a result file, figure or report names.
enum class Quantity {
  kLength,
  kForce,
  kStiffness,
  kDamping,
  kMass,
  kInertia,
  kUnbalance,
  kPressure,
  kMassDensity,
};

// The name of `quantity`'s unit in `system`: the one table of unit names (units.cpp).
// `plain` = ASCII for result files and JSON ("lbf/in", "N*s/m"); display = with middle dots and
// superscripts for figures and reports ("lbf·s/in", "kg/m³").
enum class UnitSpelling { kPlain, kDisplay };
std::string_view unit_name(Quantity quantity,
                           UnitSystem system,
                           UnitSpelling spelling = UnitSpelling::kPlain);

// Conversion factors from a case's units to SI: value_SI = value_case * factor.
// US customary (thesis): in, lbf, s; mass in lbf s^2/in; weights in lbf are divided by the
// case's g (386.4 in/s^2 by default, as in the thesis's Fortran); unbalance in oz in (weight).
// SI: m, N, s, kg; weights in N divided by g (9.80665 m/s^2 by default); unbalance in kg m.
struct UnitFactors {
  UnitSystem system = UnitSystem::kSI;
  double length = 1.0;           // case length unit -> m
  double force = 1.0;            // case force unit -> N
  double mass = 1.0;             // case mass unit -> kg (US: lbf s^2/in)
  double gravity = 9.80665;      // g in case units (length/s^2)
  double unbalance_to_si = 1.0;  // case unbalance unit -> kg m

  double stiffness() const { return force / length; }                        // -> N/m
  double damping() const { return force / length; }                          // lbf s/in -> N s/m
  double pressure() const { return force / (length * length); }              // -> Pa
  double mass_density() const { return mass / (length * length * length); }  // -> kg/m^3
  double inertia() const { return mass * length * length; }                  // -> kg m^2
  // A weight (case force unit) -> mass in kg, through the case's g.
  double weight_to_mass(double weight) const { return weight / gravity * mass; }
  // A weight density (case force / length^3) -> kg/m^3.
  double weight_density_to_mass_density(double w) const { return w / gravity * mass_density(); }
  std::string_view length_name() const { return unit_name(Quantity::kLength, system); }
  std::string_view force_name() const { return unit_name(Quantity::kForce, system); }
};

// Factors for `system`; `gravity` overrides the default g when set (case units, length/s^2).
UnitFactors unit_factors(UnitSystem system, std::optional<double> gravity = std::nullopt);

}  // namespace rotor
