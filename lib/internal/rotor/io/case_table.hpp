#pragma once
#include <toml++/toml.h>

#include <string>

#include "rotor/io/case_file.hpp"

namespace rotor {

// Reads and validates a case from a TOML document already parsed (and possibly edited: a study
// overrides values at parameter paths, study/parameter_path.hpp). The same checks and messages
// as parse_case(); `path` is used in messages only. A value inserted by an edit has no source
// position, so its messages read "path: ..." without line and column.
Case parse_case_table(const toml::table& root, const std::string& path);

}  // namespace rotor
