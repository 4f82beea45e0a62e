#pragma once
// Applying a study parameter to a case's TOML document (internal: toml++ stays out of the
// installed headers; parameter_path.hpp holds the path itself).
#include <toml++/toml.h>

#include "rotor/io/input_error.hpp"
#include "rotor/study/parameter_path.hpp"

namespace rotor::study {

// Sets the value at `path` in `root` to `value` (an integer when the case holds an integer
// there and `value` is integral). InputError at `where` when the path does not lead to a
// number's place in this case (no such table, index beyond the array, no table of that name,
// a table or string there).
void apply_parameter(toml::table& root,
                     const ParameterPath& path,
                     double value,
                     const SourceLocation& where);

}  // namespace rotor::study
