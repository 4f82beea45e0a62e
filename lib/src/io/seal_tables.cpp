#include "rotor/io/seal_tables.hpp"

#include <fmt/format.h>

#include <map>

#include "bearing_table.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_keys.hpp"
#include "rotor/io/toml_reader.hpp"

namespace rotor {
namespace {

// A bearing's keys less `rigid`, plus the added mass terms.
constexpr auto& kSealKeys = case_keys::kSeal;

constexpr std::string_view kMassKeys[4] = {"mxx", "mxy", "myx", "myy"};

}  // namespace

void read_seal_tables(const toml::table& root, const std::string& file, Case& c) {
  const auto tables = table_array(root, "seal", file);
  const std::size_t nodes = c.rotor.node_count();
  std::map<std::size_t, std::size_t> seal_at_node;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TableReader r(*tables[i], fmt::format("seal[{}]", i + 1), file, kSealKeys);
    Seal s;
    if (!r.has("k") && !r.has("kxx") && !r.has("kxy") && !r.has("kyx") && !r.has("kyy"))
      r.fail_table("needs stiffness: 'k' or 'kxx' ... 'kyy' (0 where the seal has none)");
    s.table = read_bearing(r, c.units, nodes);
    s.node = s.table.node;
    if (const auto other = seal_at_node.find(s.node); other != seal_at_node.end())
      r.fail("node", fmt::format("node {} already has a seal (seal[{}]); combine them into one",
                                 s.node + 1, other->second + 1));
    seal_at_node.emplace(s.node, i);
    s.name = r.optional_string("name").value_or(fmt::format("seal at node {}", s.node + 1));
    s.table.name = s.name;  // messages about the table name the seal
    if (r.has("m"))
      for (std::string_view key : {"mxx", "myy"})
        if (r.has(key)) r.fail("m", "is shorthand for mxx = myy = m; do not give it with mxx, myy");
    for (int e = 0; e < 4; ++e) {
      const int row = e / 2, col = e % 2;
      std::optional<double> value = r.optional_number(kMassKeys[e]);
      std::string_view key = kMassKeys[e];
      if (row == col && r.has("m")) {
        value = r.optional_number("m");
        key = "m";
      }
      if (!value) continue;
      // Negative direct added mass would make the undamped critical speed problem's matrix grow
      // with speed somewhere, which its count cannot follow (critical_speeds.hpp).
      if (row == col && *value < 0.0)
        r.fail(key, fmt::format("direct added mass must be >= 0, got {}", format_value(*value)));
      s.added_mass(row, col) = *value * c.units.mass;
    }
    // Speeds the sweep solves at must lie inside a tabulated seal's table, as for bearings.
    if (!c.sweep_rpm.empty() && s.table.is_tabulated() &&
        s.table.extrapolation == Extrapolation::kError) {
      const double lo = rad_per_s_to_rpm(s.table.min_speed());
      const double hi = rad_per_s_to_rpm(s.table.max_speed());
      const double tolerance = 1e-9 * hi;
      if (c.sweep_rpm.front() < lo - tolerance || c.sweep_rpm.back() > hi + tolerance)
        r.fail("speeds",
               fmt::format("the table covers {} to {} rpm but the sweep runs from {} to {} rpm; "
                           "extend the table or set extrapolate = \"hold\"",
                           format_value(lo), format_value(hi), format_value(c.sweep_rpm.front()),
                           format_value(c.sweep_rpm.back())));
    }
    c.rotor.seals.push_back(std::move(s));
  }
}

void read_point_mass_tables(const toml::table& root, const std::string& file, Case& c) {
  const auto tables = table_array(root, "point_mass", file);
  const std::size_t nodes = c.rotor.node_count();
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TableReader r(*tables[i], fmt::format("point_mass[{}]", i + 1), file, case_keys::kPointMass);
    Disk d;
    d.node = read_node(r, nodes);
    r.optional_string("name");
    const auto mass = r.optional_number("mass");
    const auto weight = r.optional_number("weight");
    if (mass.has_value() == weight.has_value())
      r.fail_table("give exactly one of 'mass' or 'weight'");
    if (mass) {
      r.require_positive("mass", *mass);
      d.mass = *mass * c.units.mass;
    } else {
      r.require_positive("weight", *weight);
      d.mass = c.units.weight_to_mass(*weight);
    }
    d.rotary_inertia = false;
    d.gyroscopic = false;
    c.rotor.disks.push_back(d);
  }
}

}  // namespace rotor
