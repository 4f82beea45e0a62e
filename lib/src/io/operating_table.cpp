#include "rotor/io/operating_table.hpp"

#include <fmt/format.h>

#include "rotor/io/case_keys.hpp"
#include "rotor/io/toml_reader.hpp"

namespace rotor {

std::optional<OperatingRange> read_operating_table(const toml::table& root,
                                                   const std::string& path) {
  const toml::node* node = root.get("operating");
  if (!node) return std::nullopt;
  if (!node->is_table())
    report_input_error(location_of(path, *node),
                       "'operating' must be a table, written [operating]");
  TableReader r(*node->as_table(), "operating", path, case_keys::kOperating);
  OperatingRange range;
  range.from_rpm = r.number("from");
  range.to_rpm = r.number("to");
  r.require_positive("from", range.from_rpm);
  if (range.to_rpm < range.from_rpm)
    r.fail("to", fmt::format("must be >= from ({} rpm), got {}", format_value(range.from_rpm),
                             format_value(range.to_rpm)));
  if (const auto trip = r.optional_number("trip")) {
    if (*trip < range.to_rpm)
      r.fail("trip", fmt::format("must be >= to ({} rpm, the maximum continuous speed), got {}",
                                 format_value(range.to_rpm), format_value(*trip)));
    range.trip_rpm = *trip;
  }
  return range;
}

}  // namespace rotor
