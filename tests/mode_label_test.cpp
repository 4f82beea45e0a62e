// Engineers' names for critical speed modes (lib/include/rotor/analysis/mode_label.hpp) against
// the thesis's own labels of Fig. 14 (test case 1) and Fig. 24 (test case 3).
#include "rotor/analysis/mode_label.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotor/conventions.hpp"
#include "support/test_rotors.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::load_thesis_case;

std::vector<std::string> labels(const std::string& name) {
  const Case c = load_thesis_case(name);
  const CriticalSpeeds speeds = critical_speeds(c.rotor, *c.critical_speeds);
  std::vector<std::string> out;
  for (const DeflectedShape& s : critical_speed_shapes(c.rotor, speeds.spin_speeds, {}))
    out.push_back(label_mode(c.rotor, s).text());
  return out;
}

// Fig. 14 a-c (K = 1e3): 1st rigid (translatory), 2nd rigid (conical), 3rd (free-free bending);
// Fig. 14 d-f (K = 1e8): 1st, 2nd and 3rd bending. Both idealizations must agree.
TEST(ModeLabel, Figure14UniformRotor) {
  for (const char* idealization : {"b", "c"}) {
    EXPECT_EQ(
        labels(std::string("case1-") + idealization + "-k1e3"),
        (std::vector<std::string>{"rigid translatory", "rigid conical", "free-free bending 1"}));
    EXPECT_EQ(labels(std::string("case1-") + idealization + "-k1e8"),
              (std::vector<std::string>{"bending 1", "bending 2", "bending 3"}));
  }
}

// Fig. 24: Dunkerley's overhung disk, rigid bearings; the first critical speed is the first
// bending mode even though the overhang swings opposite to the span (a sign change at the
// bearing, which is not a node of the mode), and the second is the second.
TEST(ModeLabel, Figure24OverhungDisk) {
  for (const char* experiment : {"Ia", "Ic", "If", "IIe"})
    EXPECT_EQ(labels(std::string("case3-") + experiment),
              (std::vector<std::string>{"bending 1", "bending 2"}))
        << experiment;
}

// A shape between the kinds is not named: case 1 at K = 1e6, mode 1 (bearings move half as much
// as the middle, and the shaft is visibly bent).
TEST(ModeLabel, TransitionalShapeIsUndecided) { EXPECT_EQ(labels("case1-b-k1e6").at(0), ""); }

// A shaft with overhangs beyond both bearings (0.3 m each side of a 1 m span, 50 mm steel, disks
// of `disk_mass` kg at the free ends) on springs `k` [N/m] at nodes 2 and 4 (1-based).
Rotor overhung_rotor(double k, double disk_mass) {
  using rotor::testing::spring_bearing;
  using rotor::testing::steel_section;
  Rotor r;
  for (double length : {0.3, 0.5, 0.5, 0.3}) {
    Section s = steel_section(length, 0.05);
    s.elements = 8;
    r.sections.push_back(s);
  }
  r.bearings = {spring_bearing(1, k), spring_bearing(3, k)};
  for (std::size_t node : {std::size_t{0}, std::size_t{4}}) {
    Disk d;
    d.node = node;
    d.mass = disk_mass;
    d.rotary_inertia = false;
    r.disks.push_back(d);
  }
  return r;
}

std::vector<std::string> overhung_labels(double k, double disk_mass, int count) {
  const Rotor r = overhung_rotor(k, disk_mass);
  CriticalSpeedRequest request;
  request.count = count;
  const CriticalSpeeds speeds = critical_speeds(r, request);
  std::vector<std::string> out;
  for (const DeflectedShape& s : critical_speed_shapes(r, speeds.spin_speeds, {}))
    out.push_back(label_mode(r, s).text());
  return out;
}

// Issue #16: the first bending mode of a rotor with overhangs read "bending 3", the overhangs'
// sign changes counted as nodes. On stiff springs (1e8 N/m: the bearings barely move) with
// heavy overhung disks, the overhangs swing against the span, whose first mode has no node
// between the bearings: bending 1; the second has one: bending 2 (its overhangs also swing).
TEST(ModeLabel, OverhangsDoNotAddNodesToTheSpansBendingMode) {
  EXPECT_EQ(overhung_labels(1e8, 20.0, 2), (std::vector<std::string>{"bending 1", "bending 2"}));
}

// The same on a synthetic shape: a half sine over the span with the bearings moving 0.2 of the
// largest motion and straight overhangs continuing the span's end slopes, so each overhang
// crosses zero 0.064 m outside its bearing (beyond kBearingCrossing of the 1.6 m rotor).
TEST(ModeLabel, SignChangesInsideTheOverhangsAreNotNodes) {
  const Rotor r = overhung_rotor(1e8, 20.0);
  DeflectedShape shape;
  for (int i = 0; i <= 160; ++i) {
    const double z = 0.01 * i;
    double w = 0.0;
    if (z < 0.3)
      w = 0.2 + kPi * (z - 0.3);
    else if (z > 1.3)
      w = 0.2 - kPi * (z - 1.3);
    else
      w = 0.2 + 0.8 * std::sin(kPi * (z - 0.3));
    shape.z.push_back(z);
    shape.x.emplace_back(w, 0.0);
    shape.y.emplace_back(0.0, -w);
  }
  EXPECT_EQ(label_mode(r, shape).text(), "bending 1");
}

}  // namespace
}  // namespace rotor
