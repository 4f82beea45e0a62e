#include "rotor/io/analysis_table.hpp"

#include <fmt/format.h>

#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/io/case_keys.hpp"
#include "rotor/io/toml_reader.hpp"

namespace rotor {
namespace {

// Most modes a Campbell diagram may ask for, and most speeds (each is a dense eigen solve).
constexpr std::int64_t kMaxCampbellModes = 1000;
constexpr std::int64_t kMaxCampbellPoints = 10000;
// Most DOFs times modes of a Campbell diagram: the shift-invert eigen solve keeps a Krylov basis
// of about 4 (2 modes + 8) vectors of 2 DOFs each, so this bounds its memory near 1 GB per thread
// (1000 elements x 1000 modes, or 250 000 elements x 4 modes).
constexpr double kMaxEigenDofModes = 4e6;

}  // namespace

AnalysisOptions read_analysis_table(const toml::table& root, const std::string& file) {
  AnalysisOptions options;
  const toml::table* table = optional_table(root, "analysis", file);
  if (!table) return options;
  TableReader r(*table, "analysis", file, case_keys::kAnalysis);
  if (const auto model = r.optional_string("model")) {
    const std::optional<Formulation> f = formulation_from_string(*model);
    if (!f)
      r.fail("model",
             fmt::format("'{}' is not a model; use \"exact\", \"fe\" or \"one-mass\"", *model));
    options.model = *f;
  }
  if (const auto n = r.optional_integer("elements_per_section")) {
    // Per section; parse_case() bounds the total with the sections' own `elements`.
    if (*n < 1 || static_cast<std::size_t>(*n) > kMaxElements)
      r.fail("elements_per_section",
             fmt::format("= {} must be between 1 and {}", *n, kMaxElements));
    options.fe.elements_per_section = static_cast<int>(*n);
  }
  if (const auto beam = r.optional_string("beam")) {
    bool known = false;
    for (BeamTheory t :
         {BeamTheory::kEulerBernoulli, BeamTheory::kRayleigh, BeamTheory::kTimoshenko})
      if (*beam == to_string(t)) {
        options.fe.beam = t;
        known = true;
      }
    if (!known)
      r.fail("beam", fmt::format("'{}' is not allowed; use \"euler\", \"rayleigh\" or "
                                 "\"timoshenko\"",
                                 *beam));
  }
  if (const auto gyroscopic = r.optional_bool("shaft_gyroscopic")) {
    // Bernoulli-Euler shafts have no rotary inertia, hence no gyroscopic couple to drop.
    if (options.fe.beam == BeamTheory::kEulerBernoulli)
      r.fail("shaft_gyroscopic",
             "is read only with beam = \"rayleigh\" or \"timoshenko\" (a Bernoulli-Euler "
             "shaft has no gyroscopic couple)");
    options.fe.shaft_gyroscopic = *gyroscopic;
  }
  if (options.model == Formulation::kOneMass &&
      (r.has("elements_per_section") || r.has("beam") || r.has("shaft_gyroscopic")))
    r.fail_table(
        "the one-mass model has no finite elements: remove 'elements_per_section', 'beam' and "
        "'shaft_gyroscopic'");
  return options;
}

std::optional<OneMassModel> read_one_mass_table(const toml::table& root,
                                                const std::string& file,
                                                const AnalysisOptions& analysis,
                                                const UnitFactors& u) {
  const toml::table* table = optional_table(root, "one_mass", file);
  const bool one_mass = analysis.model == Formulation::kOneMass;
  if (!one_mass) {
    if (table)
      report_input_error(location_of(file, *table),
                         "[one_mass] is read only with [analysis] model = \"one-mass\"");
    return std::nullopt;
  }
  if (!table) report_input_error({file, 1, 1}, "model = \"one-mass\" needs a [one_mass] table");
  // Everything that describes or analyses a shaft (a table silently ignored would mislead).
  for (std::string_view key : {"material", "section", "disk", "bearing", "unbalance", "campbell",
                               "critical_speeds", "critical_speed_map", "shape"})
    if (const toml::node* node = root.get(key))
      report_input_error(location_of(file, *node),
                         fmt::format("'{}' is not used by the one-mass model (its data are all in "
                                     "[one_mass]); remove it or use another model",
                                     key));
  TableReader r(*table, "one_mass", file, case_keys::kOneMass);
  OneMassModel m;
  const auto mass = r.optional_number("mass"), weight = r.optional_number("weight");
  if (mass.has_value() == weight.has_value())
    r.fail_table("give exactly one of 'mass' or 'weight'");
  if (mass) {
    r.require_positive("mass", *mass);
    m.mass = *mass * u.mass;
  } else {
    r.require_positive("weight", *weight);
    m.mass = u.weight_to_mass(*weight);
  }
  const auto eccentricity = r.optional_number("eccentricity");
  const auto unbalance = r.optional_number("unbalance");
  if (eccentricity.has_value() == unbalance.has_value())
    r.fail_table("give exactly one of 'eccentricity' (length) or 'unbalance' (as [[unbalance]])");
  if (eccentricity) {
    r.require_non_negative("eccentricity", *eccentricity);
    m.eccentricity = *eccentricity * u.length;
  } else {
    r.require_non_negative("unbalance", *unbalance);
    m.eccentricity = *unbalance * u.unbalance_to_si / m.mass;  // a = U / M
  }
  const double ks = r.number("ks");
  r.require_positive("ks", ks);
  m.shaft_stiffness = ks * u.stiffness();
  const double k = r.number("k");
  r.require_non_negative("k", k);
  m.bearing_stiffness = k * u.stiffness();
  const auto c = r.optional_number("c"), omega_c = r.optional_number("omega_c");
  if (c && omega_c) r.fail_table("give damping either as 'c' or as 'omega_c', not both");
  if (c) {
    r.require_non_negative("c", *c);
    m.bearing_damping = *c * u.damping();
  } else if (omega_c) {
    r.require_non_negative("omega_c", *omega_c);
    m.bearing_damping = *omega_c * u.stiffness();
    m.damping_times_speed = true;
  }
  return m;
}

void check_fe_mesh(const toml::table& root, const std::string& file, const Case& c) {
  // The exact Rayleigh and Timoshenko elements are uniform (timoshenko_element.hpp): a tapered
  // section's steps would be given the section's left-end properties. Rejected, not approximated.
  if (c.analysis.fe.beam != BeamTheory::kEulerBernoulli)
    for (std::size_t i = 0; i < c.rotor.sections.size(); ++i)
      if (c.rotor.sections[i].tapered()) {
        TableReader r(*root.get("analysis")->as_table(), "analysis", file, case_keys::kAnalysis);
        r.fail("beam", fmt::format("= \"{}\" needs uniform sections, but section[{}] is tapered; "
                                   "tapered sections are solved with beam = \"euler\" only",
                                   to_string(c.analysis.fe.beam), i + 1));
      }
  if (c.analysis.fe.elements_per_section == 0) return;
  const double total = static_cast<double>(c.analysis.fe.elements_per_section) *
                       static_cast<double>(c.rotor.sections.size());
  if (total <= static_cast<double>(kMaxElements)) return;
  TableReader r(*root.get("analysis")->as_table(), "analysis", file, case_keys::kAnalysis);
  r.fail("elements_per_section",
         fmt::format("gives {} finite elements; the limit is {}", total, kMaxElements));
}

void read_campbell_table(const toml::table& root, const std::string& file, Case& c) {
  const toml::table* table = optional_table(root, "campbell", file);
  if (!table) return;
  TableReader r(*table, "campbell", file, case_keys::kCampbell);
  const toml::node* speeds = r.node("speeds");
  if (!speeds) r.fail("speeds", "is required: speeds = { from = ..., to = ..., points = ... }");
  if (!speeds->is_table())
    r.fail("speeds", "must be an inline table: speeds = { from = ..., to = ..., points = ... }");
  TableReader s(*speeds->as_table(), "campbell.speeds", file, case_keys::kRange);
  const double from = s.number("from"), to = s.number("to");
  s.require_non_negative("from", from);
  if (!(to > from))
    s.fail("to", fmt::format("= {} must be greater than from = {}", format_value(to),
                             format_value(from)));
  const std::optional<std::int64_t> points = s.optional_integer("points");
  if (!points) s.fail("points", "is required");
  if (*points < 2 || *points > kMaxCampbellPoints)
    s.fail("points", fmt::format("= {} must be between 2 and {}", *points, kMaxCampbellPoints));
  const std::int64_t modes = r.optional_integer("modes").value_or(6);
  if (modes < 1 || modes > kMaxCampbellModes)
    r.fail("modes", fmt::format("= {} must be between 1 and {}", modes, kMaxCampbellModes));
  for (const Bearing* table : coefficient_tables(c.rotor)) {
    const Bearing& b = *table;
    if (b.rigid) continue;
    if (b.damping_times_speed && from == 0.0)
      s.fail("from",
             fmt::format("{} gives damping as omega_c, so c = omega_c / speed is undefined at "
                         "0 rpm; start the Campbell diagram above 0",
                         b.name));
    if (b.is_tabulated() && b.extrapolation == Extrapolation::kError) {
      const double lo = rad_per_s_to_rpm(b.min_speed()), hi = rad_per_s_to_rpm(b.max_speed());
      if (from < lo * (1.0 - 1e-9) || to > hi * (1.0 + 1e-9))
        s.fail("from", fmt::format("{}'s table covers {} to {} rpm but the Campbell diagram runs "
                                   "from {} to {} rpm; extend the table or set extrapolate = "
                                   "\"hold\"",
                                   b.name, format_value(lo), format_value(hi), format_value(from),
                                   format_value(to)));
    }
  }
  // The eigenanalysis needs memory O(DOFs x modes) (eigen_analysis.hpp): bound it.
  std::size_t nodes = 1;
  for (const Section& section : c.rotor.sections)
    nodes += static_cast<std::size_t>(c.analysis.fe.elements_per_section > 0
                                          ? c.analysis.fe.elements_per_section
                                          : section.elements);
  const double dofs = static_cast<double>(kDofsPerNode * nodes);
  if (dofs * static_cast<double>(modes) > kMaxEigenDofModes)
    r.fail_table(fmt::format(
        "the finite element mesh has {} DOFs and {} modes are asked for; DOFs x modes is limited "
        "to {} (fewer modes, elements_per_section or section elements)",
        kDofsPerNode * nodes, modes, format_value(kMaxEigenDofModes)));
  c.campbell_modes = static_cast<std::size_t>(modes);
  c.campbell_rpm.clear();
  for (std::int64_t i = 0; i < *points; ++i)
    c.campbell_rpm.push_back(from + (to - from) * static_cast<double>(i) /
                                        static_cast<double>(*points - 1));
  c.campbell_rpm.back() = to;
  s.require_ascending(c.campbell_rpm, "speeds", "rpm");
}

}  // namespace rotor
