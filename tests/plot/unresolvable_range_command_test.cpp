// `rotor plot` and `rotor report` on axis ranges narrower than doubles resolve at their magnitude
// (reliability review F2): the tick locator's loop counter passed 2^53, where adding 1 no longer
// changes it, and the commands ran until the memory ran out. Each run here must end, with its
// figures written. ctest stops the test after 60 s (tests/plot/CMakeLists.txt); the program
// itself runs under timeout(1) and a 4 GB address-space limit, so a regression cannot leave a
// runaway process behind. (The review's third reproducer, a sweep near 1e16 rpm, is covered by
// tests/plot/ticks_test.cpp: end to end its critical-speed search alone takes 10-20 s.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(ROTOR_TEST_OUTPUT_DIR) / "unresolvable_range_command_test";

// The address-space limit of the run: none under AddressSanitizer, which reserves terabytes of
// shadow memory up front and cannot start below them (the time limit still bounds the run).
#ifdef ROTOR_SANITIZED
constexpr const char* kMemoryLimit = "";
#else
constexpr const char* kMemoryLimit = "ulimit -v 4000000; ";
#endif

// The exit code of `rotor arguments`, or 137 when it had to be killed after 50 s.
int run(const std::string& arguments) {
  const std::string command = std::string(kMemoryLimit) + "timeout -s KILL 50 " +
                              std::string(ROTOR_EXECUTABLE) + " " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A damped two-section rotor (the report tests' case) with `sweep` as its [sweep] table.
fs::path write_case(const std::string& name, const std::string& sweep) {
  fs::create_directories(kOut);
  const fs::path path = kOut / (name + ".toml");
  std::ofstream(path) << "[case]\nname = \"" << name << "\"\ntitle = \"Narrow sweep\"\n"
                      << "units = \"US\"\n\n"
                      << "[[material]]\nname = \"steel\"\nE = 30e6\nweight_density = 0.283\n\n"
                      << "[[section]]\nlength = 25.0\nod = 3.0\n\n"
                      << "[[section]]\nlength = 25.0\nod = 3.0\n\n"
                      << "[[bearing]]\nnode = 1\nk = 2.0e5\nc = 50.0\n\n"
                      << "[[bearing]]\nnode = 3\nk = 2.0e5\nc = 50.0\n\n"
                      << "[[unbalance]]\nnode = 2\namount = 1.0\n\n"
                      << "[sweep]\n"
                      << sweep << "\n";
  return path;
}

TEST(UnresolvableRange, PlotOfTwoSpeedsOneUlpApartFinishes) {
  const fs::path c = write_case("one-ulp", "speeds = [5000, 5000.000000000001]");
  ASSERT_EQ(run("plot " + c.string() + " --out " + (kOut / "plot").string()), 0);
  EXPECT_TRUE(fs::is_regular_file(kOut / "plot" / "one-ulp" / "figures" / "response-node2.svg"));
}

TEST(UnresolvableRange, ReportFigureWithAOneUlpLinearRangeFinishes) {
  write_case("wide", "from = 1000\nto = 12000\npoints = 23");
  const fs::path definition = kOut / "narrow_report.toml";
  std::ofstream(definition) << "[report]\nname = \"narrow\"\ntitle = \"Narrow axes\"\n\n"
                            << "[[section]]\ntitle = \"Response\"\n\n"
                            << "[[section.figure]]\ncaption = \"Response\"\n"
                            << "kind = \"response\"\nlog_y = false\n"
                            << "y_range = [1.0, 1.0000000000000004]\n"
                            << "x_range = [1e17, 1.0000000000000006e17]\n\n"
                            << "[[section.figure.curve]]\ncase = \"wide\"\nnode = 2\n";
  ASSERT_EQ(run("report " + definition.string() + " --out " + (kOut / "report").string()), 0);
  EXPECT_TRUE(fs::is_regular_file(kOut / "report" / "narrow" / "report.html"));
}

}  // namespace
