#pragma once
#include <toml++/toml.h>

#include <optional>
#include <string>

#include "rotor/io/operating_range.hpp"

namespace rotor {

// Reads the optional `[operating]` table of a case: `from` > 0, `to` >= `from` and the optional
// `trip` >= `to`, in rpm.
// Throws InputError at the offending key.
std::optional<OperatingRange> read_operating_table(const toml::table& root,
                                                   const std::string& path);

}  // namespace rotor
