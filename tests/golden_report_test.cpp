// Golden files, the third tier of tests: the thesis report's Markdown (every table, caption and
// printed number of cases/thesis/report.toml, Figs. 13-31 and Tables 1, 3, 5, 6) must equal
// tests/golden/thesis/report.md byte for byte, the program version replaced by {VERSION}.
// A change that moves a printed digit fails here. When the change is intended, regenerate the
// file (scripts/regenerate-golden, which runs this test with ROTOR_REGENERATE_GOLDEN=1), read
// its diff, and commit it with the change that explains it.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = ROTOR_SOURCE_DIR;
const fs::path kGolden = kSource / "tests/golden/thesis/report.md";
const fs::path kOut = fs::path(ROTOR_TEST_OUTPUT_DIR) / "golden_report_test";

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first line `command` prints.
std::string first_line_of(const std::string& command) {
  std::string line;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 256> buffer{};
    if (fgets(buffer.data(), buffer.size(), pipe)) line = buffer.data();
    pclose(pipe);
  }
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

// `text` with every occurrence of `version` replaced by {VERSION}.
std::string without_version(std::string text, const std::string& version) {
  for (std::size_t at = text.find(version); at != std::string::npos;
       at = text.find(version, at + 9))
    text.replace(at, version.size(), "{VERSION}");
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(GoldenReport, ThesisReportMarkdownIsUnchanged) {
  // "rotor <version>"
  const std::string version = first_line_of(std::string(ROTOR_EXECUTABLE) + " --version");
  ASSERT_EQ(version.rfind("rotor ", 0), 0u) << version;
  const std::string describe = version.substr(6);
  ASSERT_FALSE(describe.empty());
  fs::remove_all(kOut);
  const std::string command = std::string(ROTOR_EXECUTABLE) + " report " +
                              (kSource / "cases/thesis").string() + " --out " + kOut.string() +
                              " --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string actual = without_version(read(kOut / "thesis/report.md"), describe);
  ASSERT_FALSE(actual.empty());
  if (std::getenv("ROTOR_REGENERATE_GOLDEN")) {
    fs::create_directories(kGolden.parent_path());
    std::ofstream(kGolden, std::ios::binary) << actual;
    GTEST_SKIP() << "regenerated " << kGolden;
  }
  const std::string expected = read(kGolden);
  if (actual == expected) return;
  const std::vector<std::string> a = lines_of(actual), e = lines_of(expected);
  int shown = 0;
  for (std::size_t i = 0; i < std::max(a.size(), e.size()) && shown < 10; ++i) {
    const std::string got = i < a.size() ? a[i] : "(end of file)";
    const std::string want = i < e.size() ? e[i] : "(end of file)";
    if (got == want) continue;
    ADD_FAILURE() << "line " << i + 1 << "\n  golden: " << want << "\n  now:    " << got;
    ++shown;
  }
  FAIL() << kOut / "thesis/report.md"
         << " differs from " << kGolden
         << "; if intended, run scripts/regenerate-golden and commit the new file";
}

}  // namespace
