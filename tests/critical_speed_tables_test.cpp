// The case-file tables [critical_speeds], [critical_speed_map] and [[shape]]
// (lib/include/rotor/io/critical_speed_tables.hpp) and what a case with them writes
// (critical_speed_files.hpp, summary.json): bad input rejected at its line with the message, a
// case with critical speeds and no [sweep], the CSV layouts.
#include "rotor/io/critical_speed_tables.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "rotor/case_results.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/io/critical_speed_files.hpp"
#include "rotor/io/input_error.hpp"
#include "rotor/io/result_files.hpp"

namespace rotor {
namespace {

// A uniform shaft on two springs, US units, followed by `tables`.
std::string case_text(const std::string& bearings, const std::string& tables) {
  return R"([case]
name = "t"
units = "US"

[[material]]
name = "steel"
E = 28.5e6
weight_density = 0.283

[[section]]
length = 50.0
od = 12.0

[[section]]
length = 50.0
od = 12.0
)" + bearings +
         R"(
[[unbalance]]
node = 2
amount = 0.33
)" + tables;
}

const std::string kIsotropic = R"(
[[bearing]]
node = 1
k = 1e6

[[bearing]]
node = 3
k = 1e6
)";

// The error a case text gives: "line:column: message" without the file name.
std::string error_of(const std::string& text) {
  try {
    parse_case(text, "t.toml");
  } catch (const InputError& e) {
    return std::to_string(e.location().line) + ":" + std::to_string(e.location().column) + ": " +
           e.message();
  }
  return "no error";
}

TEST(CriticalSpeedTables, RejectsBadInput) {
  EXPECT_EQ(error_of(case_text(kIsotropic, "[critical_speeds]\nbearing_stiffness = \"mean\"\n")),
            "29:1: critical_speeds: give 'max_rpm' (every critical speed below it) and/or 'count' "
            "(the first n)");
  EXPECT_EQ(error_of(case_text(kIsotropic, "[critical_speeds]\ncount = 0\n")),
            "30:9: critical_speeds.count: = 0 must be between 1 and 1000");
  EXPECT_EQ(error_of(case_text(kIsotropic,
                               "[critical_speeds]\ncount = 2\nbearing_stiffness = \"kzz\"\n")),
            "31:21: critical_speeds.bearing_stiffness: 'kzz' is not allowed; use \"anisotropic\", "
            "\"kxx\", \"kyy\" or \"mean\"");
  EXPECT_EQ(error_of(case_text(kIsotropic, "[critical_speeds]\nmax_rmp = 100\n")),
            "30:1: critical_speeds: unknown key 'max_rmp'; did you mean 'max_rpm'?");
  const std::string anisotropic = R"(
[[bearing]]
node = 1
kxx = 1e6
kyy = 2e6

[[bearing]]
node = 3
k = 1e6
)";
  // An anisotropic bearing no longer needs a choice: the default is the coupled analysis.
  EXPECT_EQ(error_of(case_text(anisotropic, "[critical_speeds]\ncount = 2\n")), "no error");
  EXPECT_EQ(parse_case(case_text(anisotropic, "[critical_speeds]\ncount = 2\n"), "t.toml")
                .critical_speeds->options.bearing_stiffness,
            BearingStiffnessChoice::kAnisotropic);
  EXPECT_EQ(parse_case(case_text(kIsotropic, "[critical_speeds]\ncount = 2\n"), "t.toml")
                .critical_speeds->options.bearing_stiffness,
            BearingStiffnessChoice::kMean);
  EXPECT_EQ(error_of(case_text(anisotropic,
                               "[critical_speeds]\ncount = 2\nbearing_stiffness = \"kyy\"\n")),
            "no error");
  EXPECT_EQ(
      error_of(case_text(
          kIsotropic, "[critical_speed_map]\nstiffness = { from = 1e3, to = 1e2, points = 5 }\n")),
      "30:32: critical_speed_map.stiffness.to: = 100 must be greater than from = 1000");
  EXPECT_EQ(error_of(case_text(kIsotropic, "[critical_speed_map]\nmodes = 3\n")),
            "29:1: critical_speed_map.stiffness: is required, as an inline table: stiffness = { "
            "from = ..., to = ..., points = ... }");
  EXPECT_EQ(error_of(case_text(kIsotropic, "[[shape]]\nspeed_rpm = -5\n")),
            "30:13: shape[1].speed_rpm: must be > 0, got -5");
}

// Critical speeds alone, no [sweep]: run_case and the writers work, summary.json carries the
// speeds (ascending), the count and the labels, and shapes.csv has >= 25 points per element for
// every critical speed and every [[shape]], in case units.
TEST(CriticalSpeedTables, CaseWithCriticalSpeedsAndNoSweep) {
  const Case c = parse_case(case_text(kIsotropic, R"(
[critical_speeds]
max_rpm = 20000

[critical_speed_map]
stiffness = { from = 1e3, to = 1e8, points = 6 }
modes = 2

[[shape]]
speed_rpm = 5000

[[shape]]
speed_rpm = 900.5
)"),
                            "t.toml");
  ASSERT_TRUE(c.sweep_rpm.empty());
  const CaseResults results = run_case(c);
  const nlohmann::json summary = nlohmann::json::parse(summary_json(c, results));
  // Table 1 at K = 1e6: 3680, 7799, 15930 rpm below 20000 rpm.
  const auto rpm = summary.at("critical_speeds_rpm").get<std::vector<double>>();
  ASSERT_EQ(rpm.size(), 3u);
  EXPECT_TRUE(std::is_sorted(rpm.begin(), rpm.end()));
  EXPECT_NEAR(rpm[0], 3680.3, 0.1);
  EXPECT_EQ(summary.at("critical_speeds").at("count_below_limit"), 3);
  EXPECT_EQ(summary.at("critical_speeds").at("text"), "3 critical speeds below 20000 rpm");
  EXPECT_EQ(summary.at("critical_speeds").at("modes").at(1).at("label"), "rigid conical");
  EXPECT_EQ(summary.at("critical_speed_map").at("rigid_bearing_rpm").size(), 2u);
  EXPECT_EQ(summary.at("critical_speed_map").at("stiffness_unit"), "lbf/in");
  EXPECT_EQ(summary.at("shapes").size(), 5u);
  EXPECT_EQ(summary.at("shapes").at(4).at("id"), "response-900.5rpm");

  const std::string map = critical_speed_map_csv(c, results);
  EXPECT_EQ(map.substr(0, map.find('\n')), "stiffness,mode,speed_rpm");
  EXPECT_NE(map.find("\n100000000,2,"), std::string::npos);
  EXPECT_EQ(std::count(map.begin(), map.end(), '\n'), 1 + 6 * 2);

  std::istringstream shapes(shapes_csv(c, results));
  std::string line;
  std::getline(shapes, line);
  EXPECT_EQ(line, "id,z,x_re,x_im,y_re,y_im");
  std::map<std::string, int> rows;
  double z_max = 0.0;
  while (std::getline(shapes, line)) {
    const std::string id = line.substr(0, line.find(','));
    ++rows[id];
    z_max = std::max(z_max, std::stod(line.substr(id.size() + 1)));
  }
  EXPECT_EQ(rows.size(), 5u);
  for (const auto& [id, count] : rows) EXPECT_GE(count, 2 * 25) << id;  // two elements
  EXPECT_EQ(rows.count("critical-3"), 1u);
  EXPECT_EQ(rows.count("response-5000rpm"), 1u);
  EXPECT_DOUBLE_EQ(z_max, 100.0);  // inches
}

}  // namespace
}  // namespace rotor

namespace rotor {
namespace {

// The coupled analysis end to end (cases/examples/friswell-5-9-2.toml, anisotropic bearings, so
// the default): summary.json gives each mode's whirl, ratio and plane, in the order of the FE
// check in critical_speeds_anisotropic_test.cpp (backward, forward, backward, forward; the split
// pairs 789.6 / 828.2 and 2370.2 / 2693.7 rpm to 0.1 rpm, the issue's damped values within the
// 0.1 rpm the damping moves them), and shapes.csv holds x real and y imaginary (x = w_x, y = i
// w_y). An isotropic case's modes keep their fields without whirl (isotropic output unchanged).
TEST(CriticalSpeedTables, AnisotropicCaseWritesTheWhirlOfEachMode) {
  const Case c = load_case(std::string(ROTOR_CASES_DIR) + "/examples/friswell-5-9-2.toml");
  ASSERT_TRUE(c.critical_speeds);
  EXPECT_EQ(c.critical_speeds->options.bearing_stiffness, BearingStiffnessChoice::kAnisotropic);
  Case critical_only = c;
  critical_only.sweep_rpm.clear();
  const CaseResults results = run_case(critical_only);
  const nlohmann::json summary = nlohmann::json::parse(summary_json(critical_only, results));
  const nlohmann::json& cs = summary.at("critical_speeds");
  EXPECT_EQ(cs.at("bearing_stiffness"), "anisotropic");
  const double rpm[4] = {789.6, 828.2, 2370.2, 2693.7};
  const char* whirl[4] = {"backward", "forward", "backward", "forward"};
  const char* plane[4] = {"y", "x", "y", "x"};
  ASSERT_EQ(cs.at("modes").size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const nlohmann::json& mode = cs.at("modes").at(k);
    EXPECT_NEAR(mode.at("speed_rpm").get<double>(), rpm[k], 0.05) << k;
    EXPECT_EQ(mode.at("whirl"), whirl[k]) << k;
    EXPECT_EQ(mode.at("whirl_plane"), plane[k]) << k;
    const double ratio = mode.at("whirl_ratio").get<double>();
    EXPECT_EQ(ratio > 0.0, std::string(whirl[k]) == "forward") << k;
    EXPECT_LT(std::abs(ratio), 1.0) << k;
  }
  std::istringstream csv(shapes_csv(critical_only, results));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string s; std::getline(fields, s, ',');) f.push_back(s);
    ASSERT_EQ(f.size(), 6u);
    EXPECT_EQ(f[3], "0") << line;  // x_im
    EXPECT_EQ(f[4], "0") << line;  // y_re
    ++rows;
  }
  EXPECT_GT(rows, 4 * 3 * 25);

  const Case isotropic = load_case(std::string(ROTOR_CASES_DIR) + "/examples/friswell-5-9-1.toml");
  Case iso = isotropic;
  iso.sweep_rpm.clear();
  const nlohmann::json iso_summary = nlohmann::json::parse(summary_json(iso, run_case(iso)));
  EXPECT_EQ(iso_summary.at("critical_speeds").at("bearing_stiffness"), "mean");
  EXPECT_FALSE(iso_summary.at("critical_speeds").at("modes").at(0).contains("whirl"));
}

}  // namespace
}  // namespace rotor
