#pragma once
// The case-file tables of an API 684 lateral study: `amount` forms of an unbalance,
// [[probe]], [[clearance]] and [[unbalance_case]] (docs/case-file.md).
#include <toml++/toml.h>

#include <string>

#include "rotor/io/case_file.hpp"
#include "rotor/io/toml_reader.hpp"

namespace rotor {

// The units `amount = { value = ..., unit = "..." }` accepts, and their size in kg m.
struct UnbalanceUnit {
  std::string_view name;
  double to_si;
};
inline constexpr UnbalanceUnit kUnbalanceUnits[] = {
    {"g*mm", 1e-6},
    {"g*in", 1e-3 * 0.0254},
    {"oz*in", 0.028349523125 * 0.0254},  // avoirdupois ounce (mass)
    {"lb*in", 0.45359237 * 0.0254},      // avoirdupois pound (mass)
    {"kg*m", 1.0},
};

// Reads the unbalance table `r` (node, amount, phase, multiplier) of case `c` (rotor, units and
// [operating] already read): `amount` is a number in the case's unbalance unit, an inline table
// `{ value, unit }` in one of kUnbalanceUnits, or "api": U = multiplier * 6350 W / N g mm with W
// the rotor mass and N = [operating] to (api_unbalance.hpp); `multiplier` (default 2) goes only
// with "api". Throws InputError at the offending key.
Unbalance read_unbalance(TableReader& r, const Case& c);

// Reads [[probe]], [[clearance]] and [[unbalance_case]] into `c`, after the rotor, [operating],
// [sweep] and [critical_speeds] are read. A one-mass case may have none of them.
void read_api_tables(const toml::table& root, const std::string& path, Case& c);

}  // namespace rotor
