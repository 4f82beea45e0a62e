#include "rotor/io/static_table.hpp"

#include <fmt/format.h>

#include "rotor/io/case_file.hpp"
#include "rotor/io/case_keys.hpp"
#include "rotor/io/toml_reader.hpp"

namespace rotor {
namespace {

constexpr std::int64_t kMaxStaticSamples = 1000;

}  // namespace

void read_static_table(const toml::table& root, const std::string& file, Case& c) {
  const toml::table* table = optional_table(root, "static", file);
  if (!table) return;
  TableReader r(*table, "static", file, case_keys::kStatic);
  StaticOptions options;
  options.gravity = Eigen::Vector2d(0.0, -c.units.gravity * c.units.length);
  if (const auto gravity = r.optional_numbers("gravity")) {
    if (gravity->size() != 2 && gravity->size() != 3)
      r.fail("gravity", fmt::format("must be [x, y] or [x, y, z] (acceleration, {}/s^2), got {} "
                                    "values",
                                    c.units.length_name(), gravity->size()));
    if ((*gravity)[0] == 0.0 && (*gravity)[1] == 0.0)
      r.fail("gravity", "has no lateral component (x and y are 0): there is nothing to solve");
    options.gravity = Eigen::Vector2d((*gravity)[0], (*gravity)[1]) * c.units.length;
  }
  if (const auto supports = r.optional_string("supports")) {
    if (*supports == "bearings") {
      options.supports = StaticSupports::kBearings;
    } else if (*supports == "rigid") {
      options.supports = StaticSupports::kRigid;
    } else {
      r.fail("supports",
             fmt::format("'{}' is not allowed; use \"bearings\" or \"rigid\"", *supports));
    }
  }
  if (const auto samples = r.optional_integer("samples_per_section")) {
    if (*samples < 1 || *samples > kMaxStaticSamples)
      r.fail("samples_per_section",
             fmt::format("must be between 1 and {}, got {}", kMaxStaticSamples, *samples));
    options.samples_per_section = static_cast<int>(*samples);
  }
  // The diagrams hold (samples + 1) rows per section.
  const double rows =
      static_cast<double>(c.rotor.sections.size()) * (options.samples_per_section + 1);
  if (rows > static_cast<double>(kMaxSweepPoints))
    r.fail("samples_per_section",
           fmt::format("gives {} rows of static.csv; the limit is {}", rows, kMaxSweepPoints));
  c.statics = options;
}

}  // namespace rotor
