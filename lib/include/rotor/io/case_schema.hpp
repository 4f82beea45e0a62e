#pragma once
#include <string>

namespace rotor {

// A JSON Schema (draft 2020-12) of the case file, generated from the reader's key tables
// (io/case_keys.hpp): every table with exactly the keys the reader allows (an unknown key fails
// validation as it fails `rotor run`), [[tables]] as arrays of tables, [case] required. It
// checks keys and the shape of the tables, not values: types, ranges and the rules between keys
// are the reader's (`rotor check`). Deterministic text, two-space indented, ending in a newline.
std::string case_file_schema();

}  // namespace rotor
