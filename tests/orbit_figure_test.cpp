// The design report's orbit page (report/figures/orbit_figure.hpp): the stations it draws (the
// compressor case drew all 56 nodes, with overprinting titles), amplitudes in the field's units
// (µm / mils, not "0.0000001 m") and each panel to its own scale (bearing orbits were dots).
#include "figures/orbit_figure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

#include "figures/labels.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/plot/orbit_grid.hpp"

namespace rotor::figures {
namespace {

// A shaft of `sections` equal sections on bearings at nodes 2 and sections, a disk at each user
// node (1-based) of `disks`, probes at the `probes` nodes, in `units`.
Case shaft(int sections,
           const std::vector<int>& disks,
           const std::vector<int>& probes,
           const std::string& units = "SI") {
  std::string text = "[case]\nname = \"s\"\nunits = \"" + units +
                     "\"\n\n[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n";
  for (int i = 0; i < sections; ++i) text += "[[section]]\nlength = 0.05\nod = 0.05\n\n";
  for (int node : disks) text += "[[disk]]\nnode = " + std::to_string(node) + "\nmass = 1\n\n";
  text +=
      "[[bearing]]\nnode = 2\nk = 1e7\nc = 1e3\n\n[[bearing]]\nnode = " + std::to_string(sections) +
      "\nk = 1e7\nc = 1e3\n\n";
  for (int node : probes)
    text += "[[probe]]\nname = \"p" + std::to_string(node) + "\"\nnode = " + std::to_string(node) +
            "\nangle = 45\n\n";
  text += "[[unbalance]]\nnode = 3\namount = 1e-4\n\n[sweep]\nfrom = 100\nto = 5000\npoints = 10\n";
  return parse_case(text, "s.toml");
}

TEST(OrbitStations, ProbesBearingsDisksAndThePeakNodeOnly) {
  const Case c = shaft(55, {10, 20, 30}, {2, 55});
  // 0-based: bearings 1 and 54, probes 1 and 54, disks 9, 19, 29, the peak at node 40.
  EXPECT_EQ(orbit_stations(c, 39), (std::vector<std::size_t>{1, 9, 19, 29, 39, 54}));
}

TEST(OrbitStations, ManyDisksAreSpreadWithinThePanelBudget) {
  std::vector<int> disks;
  for (int n = 3; n <= 53; n += 2) disks.push_back(n);  // 26 disks
  const Case c = shaft(55, disks, {});
  const std::vector<std::size_t> nodes = orbit_stations(c, 26);
  EXPECT_EQ(nodes.size(), kMaxOrbitPanels);
  EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end()));
  EXPECT_EQ(std::adjacent_find(nodes.begin(), nodes.end()), nodes.end());  // no repeats
  for (std::size_t must : {std::size_t{1}, std::size_t{54}, std::size_t{26}})
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), must), nodes.end()) << must;
}

TEST(VibrationUnit, MicrometresForSiAndMilsForUs) {
  // 1 mil = 0.001 in = 25.4 µm exactly (the inch is 25.4 mm by definition).
  const VibrationUnit us = vibration_unit(unit_factors(UnitSystem::kUS));
  EXPECT_EQ(us.name, "mils");
  EXPECT_DOUBLE_EQ(1.0 / us.per_metre, 25.4e-6);
  const VibrationUnit si = vibration_unit(unit_factors(UnitSystem::kSI));
  EXPECT_EQ(si.name, "µm");
  EXPECT_DOUBLE_EQ(si.per_metre, 1e6);
}

TEST(OrbitGrid, AmplitudesInTheFieldsUnitAndEachPanelToItsOwnScale) {
  const Case c = shaft(4, {}, {}, "US");
  NodeDisplacements d;
  // A circular forward orbit of 2.54e-6 m = 0.1 mil at node 1, 10 mils at node 2.
  d.x = {2.54e-6, 2.54e-4, 0.0, 0.0, 0.0};
  d.y = {std::complex<double>(0.0, -2.54e-6), std::complex<double>(0.0, -2.54e-4), 0.0, 0.0, 0.0};
  const plot::OrbitGrid grid = orbit_grid(c, d, {0, 1}, true);
  EXPECT_EQ(grid.unit, "mils");
  EXPECT_TRUE(grid.own_scales);
  ASSERT_EQ(grid.panels.size(), 2u);
  EXPECT_NEAR(std::abs(grid.panels[0].x), 0.1, 1e-12);
  EXPECT_NEAR(std::abs(grid.panels[1].x), 10.0, 1e-10);
  // A circle of radius r reaches r on both axes; the view is r * 1.05 rounded up to the next of
  // 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 x 10^n: 0.105 -> 0.15 and 10.5 -> 15.
  EXPECT_NEAR(plot::orbit_panel_extent(grid.panels[0]), 0.15, 1e-12);
  EXPECT_NEAR(plot::orbit_panel_extent(grid.panels[1]), 15.0, 1e-12);
  EXPECT_NEAR(plot::orbit_grid_extent(grid), 15.0, 1e-12);  // one scale: the largest orbit
}

}  // namespace
}  // namespace rotor::figures
