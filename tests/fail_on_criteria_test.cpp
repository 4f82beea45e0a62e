// `rotor report CASE --fail-on criteria` (report/cli/report_command.cpp,
// rotor/design_criteria.hpp): exit code 4 and the failures on stderr exactly when a design
// criterion fails, the report written in every case. cases/examples/api-compressor.toml meets every
// criterion; two variants of it each break one: a clearance far smaller than any response (1 nm
// radial: 75 % of it is below every response amplitude of the sweep), and an operating range that
// spans the whole sweep (every response peak inside it: API 684 gives no separation margin to a
// peak inside the range).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(ROTOR_TEST_OUTPUT_DIR) / "fail_on_criteria_test";

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string compressor() {
  return read(fs::path(ROTOR_CASES_DIR) / "examples/api-compressor.toml");
}

// Writes `text` as DIR/api-compressor.toml, runs `rotor report` on it with `options`; exit code.
int report(const std::string& name, const std::string& text, const std::string& options) {
  const fs::path dir = kOut / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "api-compressor.toml", std::ios::binary) << text;
  const std::string command = std::string(ROTOR_EXECUTABLE) + " report " +
                              (dir / "api-compressor.toml").string() + " --out " +
                              (dir / "out").string() + " --quiet " + options + " 2>'" +
                              (dir / "stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The example as it is fails two criteria (its illustrative data were not tuned to pass): the
// API 617 Level I screening (Q0/Q_A < 2, nominal and both bearing sets) and, with the minimum
// clearance bearings, the eye seal's clearance once scaled by Scc.
TEST(FailOnCriteria, CompressorExampleFailsLevelIAndScaledClearance) {
  EXPECT_EQ(report("example", compressor(), "--fail-on criteria"), 4);
  const std::string err = read(kOut / "example/stderr.txt");
  EXPECT_EQ(err.rfind("rotor: 4 design criteria failed:\n", 0), 0u) << err;
  EXPECT_NE(err.find("\n  Level I: API 617 Level I screening: a Level II analysis is required ("),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("\n  clearance: bearing set 'min': clearance 'eye-seal-1': scaled by Scc = "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("\n  Level I: bearing set 'max': "), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(kOut / "example/out/api-compressor/report.html"));
}

// Without the [[stage]] tables (no Level I screening) and with twice the eye seal's clearance,
// every remaining criterion is met: exit 0, nothing on stderr.
TEST(FailOnCriteria, VariantMeetingEveryCriterionExitsZero) {
  std::string text = compressor();
  text = text.substr(0, text.find("\n[[stage]]")) + "\n";
  text = replaced(text, "name = \"eye-seal-1\"\nnode = 11\nradial = 0.00025",
                  "name = \"eye-seal-1\"\nnode = 11\nradial = 0.0005");
  EXPECT_EQ(report("passing", text, "--fail-on criteria"), 0) << read(kOut / "passing/stderr.txt");
  EXPECT_EQ(read(kOut / "passing/stderr.txt"), "");
  EXPECT_TRUE(fs::exists(kOut / "passing/out/api-compressor/report.html"));
}

TEST(FailOnCriteria, PeakInsideOperatingRangeFailsSeparationMargin) {
  const std::string text =
      replaced(compressor(), "[operating]\nfrom = 9000\nto = 12000\ntrip = 12600",
               "[operating]\nfrom = 1000\nto = 16000");
  EXPECT_EQ(report("margin", text, "--fail-on criteria"), 4);
  const std::string err = read(kOut / "margin/stderr.txt");
  EXPECT_NE(err.find("\n  separation margin: peak at node "), std::string::npos) << err;
  EXPECT_NE(err.find("(inside the operating range)"), std::string::npos) << err;
}

TEST(FailOnCriteria, OnlyCriteriaIsAcceptedAndOnlyForCaseFiles) {
  EXPECT_EQ(report("bad-value", compressor(), "--fail-on everything"), 2);
  EXPECT_FALSE(fs::exists(kOut / "bad-value/out"));
  fs::create_directories(kOut / "definition");
  const std::string command = std::string(ROTOR_EXECUTABLE) + " report " +
                              (fs::path(ROTOR_CASES_DIR) / "thesis").string() + " --out " +
                              (kOut / "definition/out").string() + " --fail-on criteria 2>'" +
                              (kOut / "definition/stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read(kOut / "definition/stderr.txt").find("--fail-on criteria applies to a case file"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(kOut / "definition/out/thesis"));
}

}  // namespace
