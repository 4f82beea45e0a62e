#pragma once
// [static] of a case file (docs/case-file.md): the static analysis under gravity.
#include <toml++/toml.h>

#include <string>

#include "rotor/io/case_file.hpp"

namespace rotor {

// Reads the optional [static] table into c.statics: `gravity` (an array of 2 or 3 numbers
// [x, y] or [x, y, z], in the case's length unit per s^2, not all lateral components 0; default
// [0, -g] with the case's g), `supports` ("bearings", the default, or "rigid") and
// `samples_per_section` (1 to 1000, default 10). Throws InputError at the offending key.
void read_static_table(const toml::table& root, const std::string& file, Case& c);

}  // namespace rotor
