// The catalogue of bad inputs under tests/bad_input/: each file's header says the command to
// run, the exit code and the exact stderr it must produce; nothing may be written to the output
// folder. Adding a case is adding a file.
//
// Header format (the first lines of the file, in any order):
//   # command: rotor run {file} --out {out}
//   # exit: 2
//   # stderr: rotor: error: tests/bad_input/x.toml:12:10: section[1].length: must be > 0, got -25
// and, for inputs that cannot be committed (a 100 MB file, an empty one, a FIFO), optionally
//   # generate: 104857600
// which writes a file of that many bytes (TOML comment lines) to a temporary folder at test time;
// {generated} in the command and the stderr line is its path;
//   # generate: fifo
// which makes {generated} a named pipe (FIFO) that nothing writes to; or
//   # repeat: 40000 a.
// which writes the entry itself to {generated} with every `{repeat}` in it replaced by the text
// after the count ("a.") repeated that many times (an 80 KB key, kept as a two-line entry); `\n`
// in that text is a newline.
// Every command runs under `timeout`, so that an input that hangs fails its test (exit 124)
// instead of hanging the suite.
//
// Report definitions name case files in their own folder, so each is an entry of its own folder:
// tests/bad_input/reports/<name>/report.toml (the entry, with the header above; the test is
// named report_<name>) beside the case files it names.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Expectation {
  std::string file;  // relative to the source tree, as it appears in messages
  std::string name;  // the test's name
  std::string command;
  int exit_code = -1;
  std::string stderr_text;
  long long generate_bytes = -1;  // size of the generated input; -1: none
  bool generate_fifo = false;     // {generated} is a FIFO without a writer
  long long repeat_count = -1;    // {generated} is the entry with {repeat} expanded; -1: none
  std::string repeat_text;
};

// GoogleTest names a failing case by its file rather than by the bytes of the struct.
void PrintTo(const Expectation& e, std::ostream* os) { *os << e.file; }

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The entry `file` (relative to the source tree): its header lines.
Expectation read_entry(const std::string& file, const std::string& name) {
  Expectation e;
  e.file = file;
  e.name = name;
  std::ifstream in(fs::path(ROTOR_SOURCE_DIR) / file, std::ios::binary);
  std::string line;
  auto value = [&](const char* prefix) -> std::string* {
    static std::string out;
    if (line.rfind(prefix, 0) != 0) return nullptr;
    out = line.substr(std::string(prefix).size());
    return &out;
  };
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) != 0) break;
    if (auto* v = value("# command: ")) e.command = *v;
    if (auto* v = value("# exit: ")) e.exit_code = std::stoi(*v);
    if (auto* v = value("# stderr: ")) e.stderr_text = *v + "\n";
    if (auto* v = value("# generate: ")) {
      if (*v == "fifo")
        e.generate_fifo = true;
      else
        e.generate_bytes = std::stoll(*v);
    }
    if (auto* v = value("# repeat: ")) {
      const std::size_t space = v->find(' ');
      e.repeat_count = std::stoll(v->substr(0, space));
      e.repeat_text =
          replace_all(space == std::string::npos ? "" : v->substr(space + 1), "\\n", "\n");
    }
  }
  return e;
}

std::vector<Expectation> catalogue() {
  std::vector<Expectation> cases;
  const fs::path dir = fs::path(ROTOR_SOURCE_DIR) / "tests" / "bad_input";
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("README", 0) == 0 || entry.is_directory()) continue;
    cases.push_back(read_entry("tests/bad_input/" + name, entry.path().stem().string()));
  }
  if (fs::is_directory(dir / "reports"))
    for (const auto& entry : fs::directory_iterator(dir / "reports")) {
      if (!entry.is_directory()) continue;
      const std::string name = entry.path().filename().string();
      cases.push_back(
          read_entry("tests/bad_input/reports/" + name + "/report.toml", "report_" + name));
    }
  std::sort(cases.begin(), cases.end(),
            [](const Expectation& a, const Expectation& b) { return a.file < b.file; });
  return cases;
}

class BadInput : public ::testing::TestWithParam<Expectation> {};

TEST_P(BadInput, IsRejectedWithOneClearMessageAndNothingWritten) {
  const Expectation& e = GetParam();
  ASSERT_FALSE(e.command.empty()) << e.file << " has no '# command:' line";
  ASSERT_NE(e.exit_code, -1) << e.file << " has no '# exit:' line";
  const fs::path out = fs::path(::testing::TempDir()) / ("bad_input_" + e.name);
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path err = out.string() + ".stderr";
  const fs::path generated = out.string() + ".input.toml";
  fs::remove(generated);  // a FIFO left by an earlier, interrupted run
  if (e.generate_bytes >= 0) {
    const std::string line = "# generated by bad_input_test: padding to a given size\n";
    std::string text;
    while (text.size() < static_cast<std::size_t>(e.generate_bytes)) text += line;
    text.resize(static_cast<std::size_t>(e.generate_bytes));
    std::ofstream(generated, std::ios::binary) << text;
  }
  if (e.generate_fifo) {
    ASSERT_EQ(::mkfifo(generated.c_str(), 0600), 0) << generated;
  }
  if (e.repeat_count >= 0) {
    std::ifstream in(fs::path(ROTOR_SOURCE_DIR) / e.file, std::ios::binary);
    const std::string entry((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string repeated;
    for (long long i = 0; i < e.repeat_count; ++i) repeated += e.repeat_text;
    std::ofstream(generated, std::ios::binary) << replace_all(entry, "{repeat}", repeated);
  }
  std::string expected_stderr = replace_all(e.stderr_text, "{generated}", generated.string());
  std::string command = replace_all(e.command, "{file}", e.file);
  command = replace_all(command, "{generated}", generated.string());
  command = replace_all(command, "{out}", out.string());
  // A bound on a hang, not a timing check: every entry takes well under a second.
  command =
      replace_all(command, "rotor ", "timeout -k 5 60 " + std::string(ROTOR_EXECUTABLE) + " ");
  const std::string shell = "cd '" + std::string(ROTOR_SOURCE_DIR) + "' && " + command +
                            " >/dev/null 2>'" + err.string() + "' </dev/null";
  const int status = std::system(shell.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), e.exit_code) << e.file;
  std::ifstream in(err);
  const std::string actual((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(actual, expected_stderr) << e.file;
  EXPECT_TRUE(fs::is_empty(out)) << e.file << ": something was written to " << out;
  fs::remove(generated);
}

// `rotor check X` validates with the reader `rotor run X --out {out}` uses: on every entry of that
// form it exits with the same code and prints the same message (entries that fail on the command
// line or on --out are run's own and are skipped).
TEST_P(BadInput, CheckGivesTheMessageOfRun) {
  const Expectation& e = GetParam();
  const std::string prefix = "rotor run ", suffix = " --out {out}";
  if (e.command.rfind(prefix, 0) != 0 || e.command.size() <= prefix.size() + suffix.size() ||
      e.command.compare(e.command.size() - suffix.size(), suffix.size(), suffix) != 0)
    GTEST_SKIP() << e.command << " is not 'rotor run CASE --out {out}'";
  const std::string input =
      e.command.substr(prefix.size(), e.command.size() - prefix.size() - suffix.size());
  if (input.find(' ') != std::string::npos) GTEST_SKIP() << e.command;
  const fs::path out = fs::path(::testing::TempDir()) / ("bad_input_check_" + e.name);
  const fs::path err = out.string() + ".stderr";
  const fs::path generated = out.string() + ".input.toml";
  fs::remove(generated);
  if (e.generate_bytes >= 0) {
    const std::string line = "# generated by bad_input_test: padding to a given size\n";
    std::string text;
    while (text.size() < static_cast<std::size_t>(e.generate_bytes)) text += line;
    text.resize(static_cast<std::size_t>(e.generate_bytes));
    std::ofstream(generated, std::ios::binary) << text;
  }
  if (e.generate_fifo) {
    ASSERT_EQ(::mkfifo(generated.c_str(), 0600), 0) << generated;
  }
  if (e.repeat_count >= 0) {
    std::ifstream in(fs::path(ROTOR_SOURCE_DIR) / e.file, std::ios::binary);
    const std::string entry((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string repeated;
    for (long long i = 0; i < e.repeat_count; ++i) repeated += e.repeat_text;
    std::ofstream(generated, std::ios::binary) << replace_all(entry, "{repeat}", repeated);
  }
  const std::string path =
      replace_all(replace_all(input, "{file}", e.file), "{generated}", generated.string());
  const std::string shell = "cd '" + std::string(ROTOR_SOURCE_DIR) + "' && timeout -k 5 60 " +
                            std::string(ROTOR_EXECUTABLE) + " check " + path + " >/dev/null 2>'" +
                            err.string() + "' </dev/null";
  const int status = std::system(shell.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), e.exit_code) << e.file;
  std::ifstream in(err);
  const std::string actual((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(actual, replace_all(e.stderr_text, "{generated}", generated.string())) << e.file;
  fs::remove(generated);
}

INSTANTIATE_TEST_SUITE_P(Catalogue,
                         BadInput,
                         ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Expectation>& info) {
                           return info.param.name;
                         });

}  // namespace
