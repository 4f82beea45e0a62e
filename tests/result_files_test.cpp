// The result files (lib/include/rotor/io/result_files.hpp) never carry NaN or infinity (a
// singular point is an empty row with status "singular" and a JSON null with a note), and case
// text reaches them escaped (JSON) or not at all (the CSV has no free-text field).
#include "rotor/io/result_files.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "rotor/case_results.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/model/section.hpp"
#include "support/subprocess.hpp"

namespace rotor {
namespace {

namespace fs = std::filesystem;
using rotor::testing::read_text;
using rotor::testing::run_program;
using rotor::testing::write_text;

// A uniform undamped steel shaft on rigid (pinned) supports, SI: L = 1.2 m, d = 0.05 m. Its first
// natural frequency is (pi / L)^2 sqrt(E I / rho A) (Bernoulli-Euler, pinned-pinned).
constexpr double kLength = 1.2, kDiameter = 0.05, kE = 2.1e11, kRho = 7850.0;
double first_pinned_pinned_rpm() {
  const double ei = kE * circular_second_moment(kDiameter, 0.0);
  const double rho_a = kRho * circular_area(kDiameter, 0.0);
  return rad_per_s_to_rpm(std::pow(kPi / kLength, 2) * std::sqrt(ei / rho_a));
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// True when `text` has a NaN or infinity as a word of its own ("nan", "-inf", "Infinity"; not
// the "nan" in "resonance").
bool contains_nan_or_inf(const std::string& text) {
  static const std::regex kWord("(^|[^A-Za-z])(nan|inf|infinity)([^A-Za-z]|$)", std::regex::icase);
  return std::regex_search(text, kWord);
}

// Driven exactly at an undamped critical speed (a listed sweep speed, to the last digit) the
// system is singular: its rows are empty with status "singular", summary.json lists the speed
// and the peak's major semi-axis is null with a note, nothing reads NaN or inf, and `rotor run`
// exits with 3 (a numerical failure, results written).
TEST(ResultFiles, UndampedResonanceIsExplicitNeverNan) {
  const fs::path root =
      fs::path(::testing::TempDir()) / ("result_files_resonance_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const double resonance = first_pinned_pinned_rpm();
  const std::string speed = fmt::format("{:.17g}", resonance);
  // The unbalance sits mid-shaft (node 2 of two sections), where the first mode moves.
  write_text((root / "r.toml").string(),
             "[case]\nname = \"r\"\nunits = \"SI\"\n\n"
             "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
             "[[section]]\nlength = 0.5\nod = 0.05\n\n[[section]]\nlength = 0.7\nod = 0.05\n\n"
             "[[bearing]]\nnode = 1\nrigid = true\n\n[[bearing]]\nnode = 3\nrigid = true\n\n"
             "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
             "[sweep]\nspeeds = [" +
                 fmt::format("{:.17g}, {}, {:.17g}", 0.5 * resonance, speed, 1.5 * resonance) +
                 "]\n");
  const int status = run_program(
      ROTOR_EXECUTABLE, {"run", (root / "r.toml").string(), "--out", (root / "out").string(), "-q"},
      {}, (root / "log.txt").string());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << read_text((root / "log.txt").string());

  const std::string csv = read_text((root / "out" / "r" / "response.csv").string());
  const std::string json_text = read_text((root / "out" / "r" / "summary.json").string());
  EXPECT_FALSE(contains_nan_or_inf(csv)) << csv;
  EXPECT_FALSE(contains_nan_or_inf(json_text)) << json_text;
  const std::vector<std::string> lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), 1u + 3u * 3u + 1u);  // header, 3 speeds x 3 nodes, final newline
  for (std::size_t node = 1; node <= 3; ++node) {
    // The middle speed's rows: the speed as written, the node, nine empty fields, the status.
    const std::vector<std::string> fields = split(lines[3 + node], ',');
    ASSERT_EQ(fields.size(), 11u) << lines[3 + node];
    EXPECT_DOUBLE_EQ(std::stod(fields[0]), resonance);
    EXPECT_EQ(fields[1], std::to_string(node));
    for (std::size_t f = 2; f < 10; ++f) EXPECT_EQ(fields[f], "") << lines[3 + node];
    EXPECT_EQ(fields[10], "singular");
  }
  for (std::size_t row : {1u, 2u, 3u, 7u, 8u, 9u}) {
    const std::vector<std::string> fields = split(lines[row], ',');
    ASSERT_EQ(fields.size(), 11u);
    EXPECT_EQ(fields[10], "ok") << lines[row];
  }

  const nlohmann::json j = nlohmann::json::parse(json_text);
  EXPECT_EQ(j["sweep"]["status_counts"]["singular"], 1);
  ASSERT_EQ(j["sweep"]["singular_speeds_rpm"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["sweep"]["singular_speeds_rpm"][0].get<double>(), resonance);
  // The mid-span node peaks at the resonance: unbounded, major null, with a note.
  bool found = false;
  for (const auto& peak : j["peaks"]) {
    if (peak["node"] != 2) continue;
    found = true;
    EXPECT_TRUE(peak["major"].is_null());
    EXPECT_TRUE(peak["unbounded"].get<bool>());
    EXPECT_TRUE(peak["note"].is_string());
    EXPECT_NEAR(peak["speed_rpm"].get<double>(), resonance, 1e-6 * resonance);
  }
  EXPECT_TRUE(found) << json_text;
  fs::remove_all(root);
}

// Case text with quotes, '<', '&', commas, newlines, '|', a backslash, a tab and non-ASCII
// letters: summary.json carries it exactly (JSON escapes; parsing gives back the same string),
// and response.csv does not carry it at all (11 fields on every row, whatever the title).
TEST(ResultFiles, CaseTextIsEscapedInJsonAndAbsentFromCsv) {
  const std::string title = "A \"quoted\" <b>title</b> & more, with\nnewlines | pipes \\ tab\t é";
  const std::string text =
      "[case]\nname = \"t\"\nunits = \"SI\"\n"
      "title = \"A \\\"quoted\\\" <b>title</b> & more, with\\nnewlines | pipes \\\\ tab\\t é\"\n"
      "description = \"line 1\\nline 2, \\\"x\\\" | y\"\n\n"
      "[[material]]\nname = \"st,ee<l>|\\\"\"\nE = 2.1e11\ndensity = 7850\n\n"
      "[[section]]\nlength = 0.6\nod = 0.05\n\n[[section]]\nlength = 0.6\nod = 0.05\n\n"
      "[[disk]]\nnode = 2\nname = \"disk, \\\"one\\\"\\n<&>\"\nmass = 10\n\n"
      "[[bearing]]\nnode = 1\nname = \"left, <\\\"&\\\">\"\nk = 1e7\nc = 1e3\n\n"
      "[[bearing]]\nnode = 3\nk = 1e7\nc = 1e3\n\n"
      "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
      "[sweep]\nfrom = 100\nto = 20000\npoints = 40\n";
  const Case c = parse_case(text, "escape.toml");
  ASSERT_EQ(c.title, title);
  const CaseResults results = run_case(c);
  const std::string json_text = summary_json(c, results);
  const nlohmann::json j = nlohmann::json::parse(json_text);  // throws on broken JSON
  EXPECT_EQ(j["title"].get<std::string>(), title);
  // The title stays on its own line (no raw newline inside the string), and that line alone
  // parses back to the title.
  const std::size_t from = json_text.find("\"title\"");
  std::string line = json_text.substr(from, json_text.find('\n', from) - from);
  if (line.back() == ',') line.pop_back();
  EXPECT_EQ(nlohmann::json::parse("{" + line + "}")["title"].get<std::string>(), title);

  const std::string csv = response_csv(c, results);
  const std::vector<std::string> lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), 1u + 40u * 3u + 1u);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    EXPECT_EQ(split(lines[i], ',').size(), 11u) << lines[i];
  for (const char* word : {"quoted", "disk", "left", "st,ee"})
    EXPECT_EQ(csv.find(word), std::string::npos) << word;
}

// `rotor run`, `rotor plot` and `rotor report CASE` write the same result files, byte for byte
// (one writer, write_result_files): on a case with a sweep, a Campbell diagram, critical speeds
// with shapes, a map and a deflected shape, each folder has response.csv, campbell.csv,
// critical_speed_map.csv, shapes.csv and summary.json, identical across the three commands, and
// every file summary.json names exists. (plot and report used to leave out the last three.)
TEST(ResultFiles, RunPlotAndReportWriteTheSameResultFiles) {
  const fs::path root =
      fs::path(::testing::TempDir()) / ("result_files_commands_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  write_text(
      (root / "all.toml").string(),
      "[case]\nname = \"all\"\nunits = \"SI\"\n\n"
      "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
      "[[section]]\nlength = 0.5\nod = 0.05\nelements = 2\n\n"
      "[[section]]\nlength = 0.7\nod = 0.05\nelements = 2\n\n"
      "[[disk]]\nnode = 2\nmass = 5\n\n"
      "[[bearing]]\nnode = 1\nk = 1e7\nc = 1e3\n\n[[bearing]]\nnode = 3\nk = 1e7\nc = 1e3\n\n"
      "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
      "[sweep]\nfrom = 100\nto = 8000\npoints = 30\n\n"
      "[campbell]\nspeeds = { from = 0, to = 8000, points = 5 }\nmodes = 4\n\n"
      "[critical_speeds]\ncount = 2\n\n"
      "[critical_speed_map]\nstiffness = { from = 1e5, to = 1e9, points = 5 }\nmodes = 2\n\n"
      "[[shape]]\nspeed_rpm = 3000\n");
  for (const char* command : {"run", "plot", "report"}) {
    const int status = run_program(
        ROTOR_EXECUTABLE,
        {command, (root / "all.toml").string(), "--out", (root / command).string(), "-q"}, {},
        (root / "log.txt").string());
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0) << command << ": " << read_text((root / "log.txt").string());
  }
  const std::vector<std::string> files = {"response.csv", "campbell.csv", "critical_speed_map.csv",
                                          "shapes.csv", "summary.json"};
  for (const std::string& file : files) {
    const fs::path ran = root / "run" / "all" / file;
    ASSERT_TRUE(fs::is_regular_file(ran)) << file;
    const std::string expected = read_text(ran.string());
    EXPECT_GT(std::count(expected.begin(), expected.end(), '\n'), 2) << file;
    for (const char* command : {"plot", "report"}) {
      const fs::path other = root / command / "all" / file;
      ASSERT_TRUE(fs::is_regular_file(other)) << command << " " << file;
      EXPECT_TRUE(read_text(other.string()) == expected) << command << " " << file << " differs";
    }
  }
  // Every file summary.json names ("file" keys, and the CSV of each object it reports) exists.
  const nlohmann::json j =
      nlohmann::json::parse(read_text((root / "plot" / "all" / "summary.json").string()));
  ASSERT_TRUE(j.contains("critical_speed_map"));
  const fs::path plotted = root / "plot" / "all";
  EXPECT_TRUE(fs::is_regular_file(plotted / j["critical_speed_map"]["file"].get<std::string>()));
  ASSERT_TRUE(j.contains("campbell"));
  EXPECT_TRUE(fs::is_regular_file(plotted / "campbell.csv"));
  ASSERT_TRUE(j.contains("shapes"));
  EXPECT_EQ(j["shapes"].size(), 3u);  // two critical speeds, one [[shape]]
  EXPECT_TRUE(fs::is_regular_file(plotted / "shapes.csv"));
  fs::remove_all(root);
}

// response.csv never writes -0 (a zero component reached through a negation, as in the
// isotropic rotors of thesis case 1, where x_im and y_re are -0 at the disk): 0 is written.
TEST(ResultFiles, NegativeZeroIsWrittenAsZero) {
  const Case c = load_case(std::string(ROTOR_CASES_DIR) + "/thesis/case1-b-k1e3.toml");
  const std::string csv = response_csv(c, run_case(c));
  static const std::regex kNegativeZero("(^|,)-0(\\.0*)?(e[-+]?[0-9]+)?(,|\n)");
  EXPECT_FALSE(std::regex_search(csv, kNegativeZero));
  EXPECT_TRUE(std::regex_search(csv, std::regex(",0,")));  // the zeros are there, as 0
}

// A damped rotor whose system is singular is not called an undamped resonance (reliability
// issue, item 18): the warning says what was found, the speeds and the smallest reciprocal
// condition number, and the peaks' note says the system is numerically singular. Two such
// rotors: damping-only bearings at rest (nothing holds the shaft at 0 rpm), and rigid ends with
// a damper at mid-span, driven at the second pinned-pinned critical speed, whose mode has a node
// there.
TEST(ResultFiles, ADampedSingularRotorIsNotCalledAnUndampedResonance) {
  const fs::path root =
      fs::path(::testing::TempDir()) / ("result_files_damped_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string head =
      "[case]\nname = \"d\"\nunits = \"SI\"\n\n"
      "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n";
  const std::string section = "[[section]]\nlength = 0.3\nod = 0.05\n\n";
  auto run = [&](const std::string& text) {
    write_text((root / "d.toml").string(), text);
    fs::remove(root / "log.txt");
    const int status =
        run_program(ROTOR_EXECUTABLE,
                    {"run", (root / "d.toml").string(), "--out", (root / "out").string(), "-q"}, {},
                    (root / "log.txt").string());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << status;
    return read_text((root / "log.txt").string());
  };
  EXPECT_EQ(run(head + section + section +
                "[[bearing]]\nnode = 1\nk = 0\nc = 1e3\n\n[[bearing]]\nnode = 3\nk = 0\nc = 1e3\n\n"
                "[[unbalance]]\nnode = 2\namount = 1e-4\n\n[sweep]\nspeeds = [0, 1000]\n"),
            "rotor: warning: 1 of 2 speeds are singular: the system matrix is numerically "
            "singular at 0 rpm (smallest reciprocal condition number 0.0e+00; singular below "
            "1e-15) although the rotor is damped (a mode its damping does not reach, or an "
            "extreme value in the model); their rows in response.csv are empty, see "
            "summary.json\n");

  const double second = 4.0 * first_pinned_pinned_rpm();  // (2 pi / L)^2 sqrt(EI / rho A)
  const std::string log =
      run(head + section + section + section + section +
          "[[bearing]]\nnode = 1\nrigid = true\n\n[[bearing]]\nnode = 3\nk = 0\nc = 1e3\n\n"
          "[[bearing]]\nnode = 5\nrigid = true\n\n[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
          "[sweep]\nspeeds = [" +
          fmt::format("{:.17g}, {:.17g}, {:.17g}", 0.5 * second, second, 1.5 * second) + "]\n");
  EXPECT_NE(log.find("rotor: warning: 1 of 3 speeds are singular: the system matrix is "
                     "numerically singular at " +
                     fmt::format("{:.6g}", second) + " rpm"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("undamped"), std::string::npos) << log;
  const nlohmann::json j =
      nlohmann::json::parse(read_text((root / "out" / "d" / "summary.json").string()));
  int unbounded = 0;
  for (const auto& peak : j["peaks"]) {
    if (!peak["unbounded"].get<bool>()) continue;
    ++unbounded;
    EXPECT_EQ(peak["note"],
              "the system matrix is numerically singular at this speed although the rotor is "
              "damped (a mode its damping does not reach, or an extreme value in the model)");
  }
  EXPECT_GT(unbounded, 0) << j.dump(2);
  fs::remove_all(root);
}

// Critical speeds the count cannot certify (a 1 um bay between a disk and a bearing,
// critical_speeds.hpp) are never "ok": run and the design report exit 3 with a warning, and
// summary.json and the report say "uncertain" with the reason.
TEST(ResultFiles, UncertainCriticalSpeedsAreSaidEverywhere) {
  const fs::path root =
      fs::path(::testing::TempDir()) / ("result_files_uncertain_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  write_text((root / "u.toml").string(),
             "[case]\nname = \"u\"\nunits = \"SI\"\n\n"
             "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
             "[[section]]\nlength = 0.5\nod = 0.05\n\n[[section]]\nlength = 1e-6\nod = 0.05\n\n"
             "[[section]]\nlength = 0.5\nod = 0.05\n\n"
             "[[disk]]\nnode = 2\nmass = 10\nit = 0.05\nip = 0.08\n\n"
             "[[bearing]]\nnode = 1\nk = 1e7\n\n[[bearing]]\nnode = 3\nk = 1e7\n\n"
             "[[bearing]]\nnode = 4\nk = 1e7\n\n"
             "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
             "[sweep]\nfrom = 1000\nto = 20000\npoints = 20\n\n[critical_speeds]\ncount = 2\n");
  for (const char* command : {"run", "report"}) {
    const std::string log = (root / (std::string(command) + ".txt")).string();
    const int status = run_program(
        ROTOR_EXECUTABLE,
        {command, (root / "u.toml").string(), "--out", (root / "out").string(), "-q"}, {}, log);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << command;
    EXPECT_NE(read_text(log).find("rotor: warning: the critical speeds are uncertain: two shaft "
                                  "members of stiffness ratio"),
              std::string::npos)
        << read_text(log);
    const nlohmann::json j =
        nlohmann::json::parse(read_text((root / "out" / "u" / "summary.json").string()));
    EXPECT_EQ(j["critical_speeds"]["status"], "uncertain") << command;
    EXPECT_NE(j["critical_speeds"]["note"].get<std::string>().find("stiffness ratio"),
              std::string::npos);
  }
  EXPECT_NE(read_text((root / "out" / "u" / "report.md").string())
                .find("These critical speeds are uncertain and must not be relied on"),
            std::string::npos);
}

}  // namespace
}  // namespace rotor
