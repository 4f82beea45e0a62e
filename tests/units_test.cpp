// The one table of unit names (lib/include/rotor/units.hpp, unit_name): complete, and the plain
// spelling is ASCII (result files and JSON are read by scripts that expect it).
#include "rotor/units.hpp"

#include <gtest/gtest.h>

namespace rotor {
namespace {

constexpr Quantity kAll[] = {Quantity::kLength,    Quantity::kForce,    Quantity::kStiffness,
                             Quantity::kDamping,   Quantity::kMass,     Quantity::kInertia,
                             Quantity::kUnbalance, Quantity::kPressure, Quantity::kMassDensity};

TEST(UnitNames, EveryQuantityIsNamedInBothSystemsAndSpellings) {
  for (const Quantity q : kAll) {
    for (const UnitSystem system : {UnitSystem::kUS, UnitSystem::kSI}) {
      const std::string_view plain = unit_name(q, system, UnitSpelling::kPlain);
      const std::string_view display = unit_name(q, system, UnitSpelling::kDisplay);
      EXPECT_FALSE(plain.empty());
      EXPECT_FALSE(display.empty());
      for (const char ch : plain) EXPECT_LT(static_cast<unsigned char>(ch), 0x80) << plain;
    }
  }
}

TEST(UnitNames, AgreeWithTheConversionFactors) {
  // The names must name the unit the factors convert from: 1 in = 0.0254 m, 1 lbf = 4.448 N.
  const UnitFactors us = unit_factors(UnitSystem::kUS);
  const UnitFactors si = unit_factors(UnitSystem::kSI);
  EXPECT_EQ(us.length_name(), "in");
  EXPECT_DOUBLE_EQ(us.length, 0.0254);
  EXPECT_EQ(us.force_name(), "lbf");
  EXPECT_EQ(si.length_name(), "m");
  EXPECT_EQ(si.force_name(), "N");
  EXPECT_EQ(unit_name(Quantity::kStiffness, UnitSystem::kUS), "lbf/in");
  EXPECT_EQ(unit_name(Quantity::kDamping, UnitSystem::kSI, UnitSpelling::kDisplay), "N·s/m");
}

}  // namespace
}  // namespace rotor
