// The shape budget (deflected_shape.hpp, kMaxShapePoints): a shape has at most 2000 points
// whatever the subdivision, so shapes.csv and the memory of shapes stay bounded (one section of
// 1e6 elements used to give 3.3e7 points, 2.1 GB of CSV per shape), while a case of a few dozen
// elements keeps its 33 points per element and every node stays a point as long as the nodes fit.
// Rows are counted; nothing here measures time or memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "rotor/analysis/deflected_shape.hpp"
#include "rotor/case_results.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/io/critical_speed_files.hpp"

namespace rotor {
namespace {

// A 1.2 m, 50 mm steel shaft pinned at both ends (SI), in `sections` equal sections of
// `elements` elements each, with the first `count` critical speeds and their shapes.
Case pinned_shaft(int sections, int elements, int count) {
  std::string text =
      "[case]\nname = \"s\"\nunits = \"SI\"\n\n"
      "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n";
  for (int i = 0; i < sections; ++i)
    text += "[[section]]\nlength = " + std::to_string(1.2 / sections) +
            "\nod = 0.05\nelements = " + std::to_string(elements) + "\n";
  text += "\n[[bearing]]\nnode = 1\nrigid = true\n\n[[bearing]]\nnode = " +
          std::to_string(sections + 1) +
          "\nrigid = true\n\n[critical_speeds]\ncount = " + std::to_string(count) + "\n";
  return parse_case(text, "s.toml");
}

// Rows of shapes.csv per shape id.
std::map<std::string, std::size_t> rows_per_shape(const Case& c, const CaseResults& results) {
  std::istringstream csv(shapes_csv(c, results));
  std::string line;
  std::getline(csv, line);  // header
  std::map<std::string, std::size_t> rows;
  while (std::getline(csv, line)) ++rows[line.substr(0, line.find(','))];
  return rows;
}

// The reproducer: one section of 1e6 elements (the limit), three critical speeds. Each
// shape has exactly kMaxShapePoints rows, spread evenly from z = 0 to z = L, and still the exact
// pinned-pinned mode sin(n pi z / L).
TEST(ShapeBudget, MillionElementSectionGivesBoundedShapes) {
  const Case c = pinned_shaft(1, 1'000'000, 3);
  const CaseResults results = run_case(c);
  ASSERT_EQ(results.critical_shapes.size(), 3u);
  const std::map<std::string, std::size_t> rows = rows_per_shape(c, results);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& [id, count] : rows) EXPECT_EQ(count, kMaxShapePoints) << id;
  for (std::size_t mode = 0; mode < 3; ++mode) {
    const DeflectedShape& s = results.critical_shapes[mode];
    ASSERT_EQ(s.z.size(), kMaxShapePoints);
    EXPECT_EQ(s.z.front(), 0.0);
    EXPECT_DOUBLE_EQ(s.z.back(), 1.2);
    EXPECT_TRUE(std::is_sorted(s.z.begin(), s.z.end()));
    const double n = static_cast<double>(mode + 1);
    double error = 0.0;
    for (std::size_t i = 0; i < s.z.size(); ++i)
      error = std::max(
          error, std::abs(std::abs(s.x[i].real()) - std::abs(std::sin(n * kPi * s.z[i] / 1.2))));
    EXPECT_LT(error, 1e-6) << "mode " << mode + 1;
  }
}

// Under the budget nothing changes: 2 sections of 4 elements, 33 points per element (8 x 32 + 1).
TEST(ShapeBudget, SmallCaseKeeps33PointsPerElement) {
  const Case c = pinned_shaft(2, 4, 2);
  const CaseResults results = run_case(c);
  for (const auto& [id, count] : rows_per_shape(c, results)) EXPECT_EQ(count, 8u * 32u + 1u) << id;
}

// Over the budget with fewer nodes than points: 100 sections of 50 elements (5000 parts) keep
// every node as a point, and the points per shape stay within the budget.
TEST(ShapeBudget, EveryNodeIsAPointWhenTheNodesFit) {
  const Case c = pinned_shaft(100, 50, 1);
  const CaseResults results = run_case(c);
  ASSERT_EQ(results.critical_shapes.size(), 1u);
  const DeflectedShape& s = results.critical_shapes[0];
  EXPECT_LE(s.z.size(), kMaxShapePoints);
  EXPECT_GT(s.z.size(), kMaxShapePoints - 100);  // the budget is used, not wasted
  for (double z : c.rotor.node_positions())
    EXPECT_NE(std::find(s.z.begin(), s.z.end(), z), s.z.end()) << "node at z = " << z;
}

// More sections than points (3000 one-element sections): kMaxShapePoints points, evenly spaced.
TEST(ShapeBudget, MoreNodesThanPointsAreSampledEvenly) {
  const Case c = pinned_shaft(3000, 1, 1);
  const CaseResults results = run_case(c);
  ASSERT_EQ(results.critical_shapes.size(), 1u);
  const DeflectedShape& s = results.critical_shapes[0];
  ASSERT_EQ(s.z.size(), kMaxShapePoints);
  EXPECT_EQ(s.z.front(), 0.0);
  EXPECT_NEAR(s.z.back(), 1.2, 1e-12);
  const double step = 1.2 / static_cast<double>(kMaxShapePoints - 1);
  for (std::size_t i = 1; i < s.z.size(); ++i) EXPECT_NEAR(s.z[i] - s.z[i - 1], step, 1e-9);
}

}  // namespace
}  // namespace rotor
