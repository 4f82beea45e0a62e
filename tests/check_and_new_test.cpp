// `rotor check` (validate without solving) and `rotor new` (a starter case): report/cli/
// check_command.cpp, new_command.cpp. The catalogue half of `check` (its message equals run's on
// every bad input) is BadInput.CheckGivesTheMessageOfRun in bad_input_test.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(ROTOR_TEST_OUTPUT_DIR) / "check_and_new_test";

// Runs `rotor <arguments>` with stdout to `stdout_file` and stderr to `stderr_file`; the exit code.
int rotor(const std::string& arguments, const fs::path& stdout_file, const fs::path& stderr_file) {
  const std::string command = std::string(ROTOR_EXECUTABLE) + " " + arguments + " >'" +
                              stdout_file.string() + "' 2>'" + stderr_file.string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Check, ValidCaseExitsZeroAndWritesNothing) {
  const fs::path dir = kOut / "valid";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path case_file = fs::path(ROTOR_CASES_DIR) / "thesis/case2-full-2el.toml";
  // Run from `dir`: `check` has no --out, and must not write into the working directory either.
  const std::string command = "cd '" + dir.string() + "' && " + std::string(ROTOR_EXECUTABLE) +
                              " check " + case_file.string() + " >'" +
                              (kOut / "valid.out").string() + "' 2>'" +
                              (kOut / "valid.err").string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(read(kOut / "valid.err"), "");
  EXPECT_EQ(read(kOut / "valid.out"),
            case_file.string() + ": valid case 'case2-full-2el'; nothing solved\n");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Check, QuietPrintsNothing) {
  fs::create_directories(kOut);
  const fs::path case_file = fs::path(ROTOR_CASES_DIR) / "examples/api-compressor.toml";
  EXPECT_EQ(rotor("check -q " + case_file.string(), kOut / "q.out", kOut / "q.err"), 0);
  EXPECT_EQ(read(kOut / "q.out"), "");
  EXPECT_EQ(read(kOut / "q.err"), "");
}

// Each starter passes `check` and `run` (exit 0: every point solved, nothing uncertain), and the
// run finds the critical speeds the starter asks for.
class NewCase : public ::testing::TestWithParam<std::string> {};

TEST_P(NewCase, StarterPassesCheckAndRun) {
  const std::string units = GetParam();
  const fs::path dir = kOut / ("new-" + units);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path starter = dir / "starter.toml";
  ASSERT_EQ(rotor("new --units " + units, starter, dir / "new.err"), 0);
  EXPECT_EQ(read(dir / "new.err"), "");
  EXPECT_NE(read(starter).find("units = \"" + units + "\""), std::string::npos);
  EXPECT_EQ(rotor("check " + starter.string(), dir / "check.out", dir / "check.err"), 0)
      << read(dir / "check.err");
  ASSERT_EQ(rotor("run " + starter.string() + " --out " + (dir / "out").string() + " --quiet",
                  dir / "run.out", dir / "run.err"),
            0)
      << read(dir / "run.err");
  EXPECT_EQ(read(dir / "run.err"), "");
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "out/starter/summary.json"));
  ASSERT_TRUE(summary.contains("critical_speeds")) << summary.dump(1).substr(0, 2000);
}

INSTANTIATE_TEST_SUITE_P(Units, NewCase, ::testing::Values("SI", "US"));

TEST(NewCase, DefaultIsSiAndUnknownUnitsAreBadInput) {
  fs::create_directories(kOut);
  ASSERT_EQ(rotor("new", kOut / "default.toml", kOut / "default.err"), 0);
  ASSERT_EQ(rotor("new --units SI", kOut / "si.toml", kOut / "si.err"), 0);
  EXPECT_EQ(read(kOut / "default.toml"), read(kOut / "si.toml"));
  EXPECT_EQ(rotor("new --units metric", kOut / "bad.out", kOut / "bad.err"), 2);
  EXPECT_EQ(read(kOut / "bad.out"), "");
  EXPECT_EQ(read(kOut / "bad.err").rfind("rotor: error: ", 0), 0u) << read(kOut / "bad.err");
}

}  // namespace
