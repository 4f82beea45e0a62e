#pragma once
// Where a study parameter lives in its case file: a path into the case's TOML document, whose
// value the parameter overrides before the case is read (and validated) by the case reader
// itself (io/case_table.hpp), so a value a case file could not hold fails with the case's own
// message. Applying one (apply_parameter) is internal:
// lib/internal/rotor/study/apply_parameter.hpp.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rotor/io/input_error.hpp"

namespace rotor::study {

// Path grammar (docs/study.md): parts separated by '.'; a part is a key, `key[i]` (the i-th,
// 1-based, table of the array of tables `key`: `section[3].od`), or, right after the key of an
// array of tables, the `name` of one of its tables (`bearing.left.kxx`); a part with spaces or
// dots is quoted (`bearing."left bearing".kxx`). The last part is the
// key whose value is replaced; it may be absent from the case (a default value made explicit).
struct PathPart {
  std::string key;
  std::optional<std::size_t> index;  // 1-based, as written
};
struct ParameterPath {
  std::string text;  // as written in the study file
  std::vector<PathPart> parts;
};

// Parses `text`; InputError at `where` when it is not a path.
ParameterPath parse_parameter_path(const std::string& text, const SourceLocation& where);

}  // namespace rotor::study
