#include "rotor/io/api_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "rotor/analysis/api_unbalance.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_keys.hpp"
#include "rotor/io/critical_speed_tables.hpp"

namespace rotor {
namespace {

// A 1-based node number of table `r` -> 0-based, checked against the rotor.
std::size_t read_station(TableReader& r, std::size_t node_count) {
  const std::optional<std::int64_t> node = r.optional_integer("node");
  if (!node) r.fail("node", "is required");
  if (*node < 1 || static_cast<std::size_t>(*node) > node_count)
    r.fail("node",
           fmt::format("is out of range: the rotor has nodes 1 to {}, got {}", node_count, *node));
  return static_cast<std::size_t>(*node - 1);
}

// Names that become file names (response-<name>.csv) or CSV fields: letters, digits, '_', '-',
// '.', not starting with '.', at most 100 characters.
bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
}

std::string read_name(TableReader& r,
                      const std::string& fallback,
                      std::set<std::string>& seen,
                      std::string_view what) {
  const std::optional<std::string> given = r.optional_string("name");
  const std::string name = given.value_or(fallback);
  if (given && !valid_name(name))
    r.fail("name", fmt::format("'{}' is not a valid {} name (letters, digits, '_', '-', '.'; not "
                               "starting with '.'; at most 100 characters)",
                               name, what));
  if (!seen.insert(name).second) r.fail("name", fmt::format("'{}' is used twice", name));
  return name;
}

std::vector<Probe> read_probes(const toml::table& root, const std::string& path, const Case& c) {
  std::vector<Probe> probes;
  std::set<std::string> seen;
  const auto tables = table_array(root, "probe", path);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TableReader r(*tables[i], fmt::format("probe[{}]", i + 1), path, case_keys::kProbe);
    Probe p;
    p.node = read_station(r, c.rotor.node_count());
    const double angle = r.number("angle");
    if (angle < -360.0 || angle > 360.0)
      r.fail("angle",
             fmt::format("must be between -360 and 360 degrees, got {}", format_value(angle)));
    p.angle = angle * kPi / 180.0;
    p.name = read_name(r, fmt::format("probe{}", i + 1), seen, "probe");
    probes.push_back(p);
  }
  return probes;
}

std::vector<Clearance> read_clearances(const toml::table& root,
                                       const std::string& path,
                                       const Case& c) {
  std::vector<Clearance> clearances;
  std::set<std::string> seen;
  const auto tables = table_array(root, "clearance", path);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TableReader r(*tables[i], fmt::format("clearance[{}]", i + 1), path, case_keys::kClearance);
    Clearance cl;
    cl.node = read_station(r, c.rotor.node_count());
    const double radial = r.number("radial");
    r.require_positive("radial", radial);
    cl.radial = radial * c.units.length;
    cl.name = read_name(r, fmt::format("clearance{}", i + 1), seen, "clearance");
    if (!c.operating)
      r.fail_table(
          "needs [operating] (its 'to', the maximum continuous speed, sets the amplitude limit "
          "the clearance check is scaled by)");
    clearances.push_back(cl);
  }
  return clearances;
}

std::vector<UnbalanceCase> read_unbalance_cases(const toml::table& root,
                                                const std::string& path,
                                                const Case& c) {
  std::vector<UnbalanceCase> cases;
  std::set<std::string> seen;
  const auto tables = table_array(root, "unbalance_case", path);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string where = fmt::format("unbalance_case[{}]", i + 1);
    TableReader r(*tables[i], where, path, case_keys::kUnbalanceCase);
    UnbalanceCase uc;
    if (!r.has("name")) r.fail("name", "is required (it names the case's result files)");
    uc.name = read_name(r, "", seen, "unbalance case");
    const auto mode = r.optional_integer("api_mode");
    const auto unbalances = table_array(r.table(), "unbalance", path);
    if (mode && !unbalances.empty())
      r.fail_table("give either [[unbalance_case.unbalance]] tables or 'api_mode', not both");
    if (!mode && unbalances.empty())
      r.fail_table("has no unbalances: give [[unbalance_case.unbalance]] tables or 'api_mode'");
    if (mode) {
      if (!c.critical_speeds)
        r.fail("api_mode", "needs [critical_speeds]: the unbalance is placed on that mode's shape");
      if (*mode < 1 || *mode > kMaxCriticalSpeedCount)
        r.fail("api_mode",
               fmt::format("must be between 1 and {}, got {}", kMaxCriticalSpeedCount, *mode));
      if (c.critical_speeds->count > 0 && *mode > c.critical_speeds->count)
        r.fail("api_mode", fmt::format("asks for mode {} but [critical_speeds] count = {}", *mode,
                                       c.critical_speeds->count));
      if (!c.operating)
        r.fail("api_mode", "needs [operating]: its 'to' is the N of U = 6350 W / N");
      if (!journal_static_masses(c.rotor))
        r.fail("api_mode",
               fmt::format("needs the journal static loads, computed for one or two bearings; "
                           "the rotor has {}",
                           c.rotor.bearings.size()));
      ApiPlacement api;
      api.mode = static_cast<std::size_t>(*mode - 1);
      if (const auto multiplier = r.optional_number("multiplier")) {
        r.require_positive("multiplier", *multiplier);
        api.multiplier = *multiplier;
      }
      uc.api = api;
    } else {
      if (r.has("multiplier"))
        r.fail("multiplier", "goes with 'api_mode' (or on an unbalance with amount = \"api\")");
      for (std::size_t k = 0; k < unbalances.size(); ++k) {
        TableReader u(*unbalances[k], fmt::format("{}.unbalance[{}]", where, k + 1), path,
                      case_keys::kUnbalance);
        uc.unbalances.push_back(read_unbalance(u, c));
      }
    }
    cases.push_back(std::move(uc));
  }
  return cases;
}

}  // namespace

Unbalance read_unbalance(TableReader& r, const Case& c) {
  Unbalance ub;
  ub.node = read_station(r, c.rotor.node_count());
  const toml::node* amount = r.node("amount");
  if (!amount) r.fail("amount", "is required");
  if (const toml::table* table = amount->as_table()) {
    TableReader a(*table, r.where() + ".amount", r.file(), case_keys::kAmount);
    const double value = a.number("value");
    a.require_non_negative("value", value);
    const std::string unit = a.string("unit");
    const auto found = std::find_if(std::begin(kUnbalanceUnits), std::end(kUnbalanceUnits),
                                    [&](const UnbalanceUnit& u) { return u.name == unit; });
    if (found == std::end(kUnbalanceUnits))
      a.fail("unit", fmt::format("'{}' is not an unbalance unit; use \"g*mm\", \"g*in\", "
                                 "\"oz*in\", \"lb*in\" or \"kg*m\"",
                                 unit));
    ub.mass_eccentricity = value * found->to_si;
  } else if (amount->is_string()) {
    // Any other string is the type error every number gets ("must be a number, not a string").
    if (*r.optional_string("amount") != "api") r.number("amount");
    if (!c.operating)
      r.fail("amount", "\"api\" needs [operating]: its 'to' is the N of U = 6350 W / N");
    double multiplier = 2.0;
    if (const auto m = r.optional_number("multiplier")) {
      r.require_positive("multiplier", *m);
      multiplier = *m;
    }
    ub.mass_eccentricity =
        api_unbalance_amount(rotor_mass(c.rotor), c.operating->to_rpm, multiplier);
  } else {
    const double value = r.number("amount");
    r.require_non_negative("amount", value);
    ub.mass_eccentricity = value * c.units.unbalance_to_si;
  }
  if (!amount->is_string() && r.has("multiplier"))
    r.fail("multiplier", "goes only with amount = \"api\"");
  ub.phase = r.optional_number("phase").value_or(0.0) * kPi / 180.0;
  return ub;
}

void read_api_tables(const toml::table& root, const std::string& path, Case& c) {
  if (c.one_mass) {
    for (const char* key : {"probe", "clearance", "unbalance_case"})
      if (const toml::node* n = root.get(key))
        report_input_error(location_of(path, *n),
                           fmt::format("'{}' is not available with the one-mass model", key));
    return;
  }
  c.probes = read_probes(root, path, c);
  c.clearances = read_clearances(root, path, c);
  c.unbalance_cases = read_unbalance_cases(root, path, c);
}

}  // namespace rotor
