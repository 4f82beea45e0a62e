// `rotor report` and `rotor plot` end to end: the files they write, byte-identical on rerun.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(ROTOR_TEST_OUTPUT_DIR) / "report_command_test";

int run(const std::string& arguments) {
  const std::string command = std::string(ROTOR_EXECUTABLE) + " " + arguments + " >/dev/null";
  return std::system(command.c_str());
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every regular file under `dir`, relative, sorted.
std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), dir));
  std::sort(files.begin(), files.end());
  return files;
}

void expect_identical_folders(const fs::path& a, const fs::path& b) {
  const std::vector<fs::path> files = files_under(a);
  ASSERT_EQ(files, files_under(b));
  for (const fs::path& f : files) EXPECT_TRUE(read(a / f) == read(b / f)) << f << " differs";
}

TEST(ReportCommand, DefinitionReportIsByteIdenticalOnRerun) {
  const std::string definition = std::string(ROTOR_TEST_DATA_DIR) + "/report/small_report.toml";
  ASSERT_EQ(run("report " + definition + " --out " + (kOut / "first").string()), 0);
  ASSERT_EQ(run("report " + definition + " --out " + (kOut / "second").string()), 0);
  const fs::path first = kOut / "first" / "small", second = kOut / "second" / "small";
  for (const char* name : {"report.html", "report.md", "figures/fig1.svg", "figures/fig1.png",
                           "figures/fig2.svg", "figures/fig3.png"})
    EXPECT_TRUE(fs::is_regular_file(first / name)) << name;
  expect_identical_folders(first, second);
}

TEST(ReportCommand, DesignReportIsByteIdenticalOnRerunAndKeepsTheRunFiles) {
  const std::string c = std::string(ROTOR_TEST_DATA_DIR) + "/report/escaping.toml";
  ASSERT_EQ(run("report " + c + " --out " + (kOut / "design1").string()), 0);
  ASSERT_EQ(run("report " + c + " --out " + (kOut / "design2").string()), 0);
  const fs::path first = kOut / "design1" / "escaping";
  for (const char* name : {"report.html", "report.md", "response.csv", "summary.json",
                           "figures/schematic.svg", "figures/response-node1.png"})
    EXPECT_TRUE(fs::is_regular_file(first / name)) << name;
  expect_identical_folders(first, kOut / "design2" / "escaping");
}

TEST(PlotCommand, WritesTheStandardFiguresBesideTheResults) {
  const std::string c = std::string(ROTOR_CASES_DIR) + "/thesis/case3-IIa.toml";
  ASSERT_EQ(run("plot " + c + " --out " + (kOut / "plot").string()), 0);
  const fs::path folder = kOut / "plot" / "case3-IIa";
  for (const char* name :
       {"response.csv", "summary.json", "figures/schematic.png", "figures/schematic.svg",
        "figures/response-node5.png", "figures/orbits-peak1.svg", "figures/mode-shapes.png"})
    EXPECT_TRUE(fs::is_regular_file(folder / name)) << name;
}

TEST(ReportCommand, BadDefinitionIsExitCode2) {
  const fs::path bad = kOut / "bad.toml";
  fs::create_directories(kOut);
  std::ofstream(bad) << "[report]\nname = \"bad\"\ntitle = \"x\"\nnmae = 1\n";
  EXPECT_EQ(WEXITSTATUS(run("report " + bad.string() + " --out " + (kOut / "bad").string() +
                            " 2>/dev/null")),
            2);
  EXPECT_FALSE(fs::exists(kOut / "bad" / "bad"));
}

// The exit code of `rotor arguments`, its stderr in `stderr_text`.
int run_capturing_stderr(const std::string& arguments, std::string& stderr_text) {
  fs::create_directories(kOut);
  const fs::path log = kOut / "stderr.txt";
  const int status = run(arguments + " 2>" + log.string());
  stderr_text = read(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every value of `attribute="..."` in `text`, in order.
std::vector<std::string> attribute_values(const std::string& text, const std::string& attribute) {
  std::vector<std::string> values;
  const std::string open = " " + attribute + "=\"";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    at += open.size();
    values.push_back(text.substr(at, text.find('"', at) - at));
  }
  return values;
}

void expect_unique_ids(const fs::path& folder) {
  for (const char* file : {"report.html", "report.md"}) {
    const std::vector<std::string> ids = attribute_values(read(folder / file), "id");
    EXPECT_GT(ids.size(), 3u) << folder / file;
    std::map<std::string, int> seen;
    for (const std::string& id : ids) ++seen[id];
    for (const auto& [id, count] : seen) EXPECT_EQ(count, 1) << folder / file << ": id " << id;
  }
}

// A rotor with every section of a design report: critical speeds, a sweep with peaks, orbits,
// and a Campbell diagram (whose section and figure were both id="campbell", and the peaks
// section and table both id="peaks").
const char* const kFullCase =
    "[case]\nname = \"full\"\nunits = \"SI\"\n\n"
    "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
    "[[section]]\nlength = 0.5\nod = 0.05\n\n[[section]]\nlength = 0.5\nod = 0.05\n\n"
    "[[bearing]]\nnode = 1\nk = 1e7\nc = 1e3\n\n[[bearing]]\nnode = 3\nk = 1e7\nc = 1e3\n\n"
    "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
    "[sweep]\nfrom = 100\nto = 8000\npoints = 30\n\n"
    "[operating]\nfrom = 3000\nto = 3600\n\n"
    "[campbell]\nspeeds = { from = 500, to = 8000, points = 5 }\nmodes = 4\n";

TEST(ReportCommand, EveryIdIsUniqueInDesignAndDefinitionReports) {
  fs::create_directories(kOut);
  std::ofstream(kOut / "full.toml") << kFullCase;
  const std::string cases[] = {(kOut / "full.toml").string(),
                               std::string(ROTOR_TEST_DATA_DIR) + "/report/escaping.toml",
                               std::string(ROTOR_CASES_DIR) + "/thesis/case3-IIa.toml"};
  for (const std::string& c : cases) {
    ASSERT_EQ(run("report " + c + " -q --out " + (kOut / "ids").string()), 0) << c;
    expect_unique_ids(kOut / "ids" / fs::path(c).stem());
  }
  EXPECT_NE(read(kOut / "ids" / "full" / "report.html").find("id=\"campbell\""), std::string::npos);
  const std::string definition = std::string(ROTOR_TEST_DATA_DIR) + "/report/small_report.toml";
  ASSERT_EQ(run("report " + definition + " -q --out " + (kOut / "ids").string()), 0);
  expect_unique_ids(kOut / "ids" / "small");
}

TEST(ReportCommand, FileNameWithABacktickStaysOneCodeSpanInMarkdown) {
  // A backtick in the name closed the one-backtick code span and put raw <img> into report.md.
  const std::string name = "x` <img src=x onerror=alert(1)> `.toml";
  fs::create_directories(kOut / "backtick");
  {
    std::ofstream out(kOut / "backtick" / name);
    out << read(fs::path(ROTOR_TEST_DATA_DIR) / "report" / "escaping.toml");
  }
  ASSERT_EQ(run("report '" + (kOut / "backtick" / name).string() + "' -q --out " +
                (kOut / "backtick" / "out").string()),
            0);
  const std::string md = read(kOut / "backtick" / "out" / "escaping" / "report.md");
  const std::string line = "\n- Case file: ``x` <img src=x onerror=alert(1)> `.toml (";
  const std::size_t at = md.find(line);
  ASSERT_NE(at, std::string::npos) << md.substr(0, 400);
  const std::size_t end = md.find('\n', at + 1);
  EXPECT_EQ(md.substr(end - 3, 3), ")``") << md.substr(at, end - at);
  EXPECT_EQ(md.find("<img", end), std::string::npos);  // the input-file table escapes it too
  const std::string html = read(kOut / "backtick" / "out" / "escaping" / "report.html");
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
}

// The first pinned-pinned critical speed [rpm] of the 1.2 m steel shaft of 50 mm below:
// (pi / L)^2 sqrt(E I / (rho A)) rad/s.
std::string pinned_pinned_rpm() {
  const double pi = 3.14159265358979323846;
  const double d = 0.05, length = 1.2;
  const double i = pi * d * d * d * d / 64.0, a = pi * d * d / 4.0;
  const double omega = (pi / length) * (pi / length) * std::sqrt(2.1e11 * i / (7850.0 * a));
  std::ostringstream out;
  out << std::setprecision(17) << omega * 60.0 / (2.0 * pi);
  return out.str();
}

// An undamped rotor on rigid supports whose sweep has its first critical speed to the last digit:
// that speed is singular (tests/result_files_test.cpp for `rotor run`).
void write_resonant_case(const fs::path& path) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "[case]\nname = \"resonant\"\nunits = \"SI\"\n\n"
                      << "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
                      << "[[section]]\nlength = 0.5\nod = 0.05\n\n"
                      << "[[section]]\nlength = 0.7\nod = 0.05\n\n"
                      << "[[bearing]]\nnode = 1\nrigid = true\n\n"
                      << "[[bearing]]\nnode = 3\nrigid = true\n\n"
                      << "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
                      << "[sweep]\nspeeds = [3000, " << pinned_pinned_rpm() << ", 9000]\n";
}

TEST(ReportCommand, SingularPointsAreExitCode3WithAWarningInBothKindsOfReport) {
  const fs::path dir = kOut / "singular";
  write_resonant_case(dir / "resonant.toml");
  std::string err;
  EXPECT_EQ(run_capturing_stderr("report " + (dir / "resonant.toml").string() + " -q --out " +
                                     (dir / "out").string(),
                                 err),
            3);
  EXPECT_NE(err.find("rotor: warning: 1 of 3 speeds are singular"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "resonant" / "report.html"));

  // A definition whose curve reads the same sweep (the definition report exited 0, silently).
  std::ofstream(dir / "report.toml")
      << "[report]\nname = \"singular\"\ntitle = \"Singular\"\n\n"
      << "[[section]]\ntitle = \"Response\"\n\n"
      << "[[section.figure]]\ncaption = \"Response\"\nkind = \"response\"\n\n"
      << "[[section.figure.curve]]\ncase = \"resonant\"\nnode = 2\n";
  EXPECT_EQ(
      run_capturing_stderr("report " + dir.string() + " -q --out " + (dir / "out").string(), err),
      3);
  EXPECT_NE(err.find("rotor: warning: 1 speed in the report's sweeps is singular"),
            std::string::npos)
      << err;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "singular" / "report.html"));
}

}  // namespace
