// Disks from geometry ([[disk]] od, id, width, material; docs/case-file.md): mass and inertias
// of an annular disk against the closed form, computed here by hand for Friswell et al.'s
// Example 5.9.1 disks, and the example case's critical speeds against the review's figures.
#include <gtest/gtest.h>

#include <string>

#include "rotor/analysis/critical_speeds.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::case_path;
using rotor::testing::relatively_near;

// m = rho pi w (D^2 - d^2) / 4, I_P = m (D^2 + d^2) / 8, I_T = I_P / 2 + m w^2 / 12 with
// rho = 7810 kg/m^3, w = 0.07 m, d = 0.05 m and D = 0.28 / 0.35 m, evaluated outside the program
// (python3, double precision). 1e-13: rounding only.
TEST(DiskGeometry, AnnularDiskMassAndInertiasAreTheClosedForm) {
  const Case c = load_case(case_path("examples/friswell-5-9-1.toml"));
  ASSERT_EQ(c.rotor.disks.size(), 2u);
  const double expected[2][3] = {{32.58972765304033, 0.32956362089137037, 0.17808928257067666},
                                 {51.5252611115262, 0.8050822048675967, 0.42358058405433824}};
  for (int k = 0; k < 2; ++k) {
    const Disk& d = c.rotor.disks[k];
    EXPECT_TRUE(relatively_near(d.mass, expected[k][0], 1e-13)) << k;
    EXPECT_TRUE(relatively_near(d.polar_inertia, expected[k][1], 1e-13)) << k;
    EXPECT_TRUE(relatively_near(d.transverse_inertia, expected[k][2], 1e-13)) << k;
  }
}

// The same rotor's undamped critical speeds against ROSS's Euler-beam model at 64 elements per
// section with its disks from DiskElement.from_geometry (shared/reviews/ross-side-by-side.md,
// ex591: 830.4005, 2761.0764, 8838.4383, 10677.6681 rpm). 2e-7: the review measured the two
// programs 6e-8 apart, and prints 8 digits.
TEST(DiskGeometry, FriswellExampleCriticalSpeedsMatchThePeer) {
  const Case c = load_case(case_path("examples/friswell-5-9-1.toml"));
  ASSERT_TRUE(c.critical_speeds.has_value());
  const CriticalSpeeds result = critical_speeds(c.rotor, *c.critical_speeds);
  const double ross_rpm[4] = {830.4005, 2761.0764, 8838.4383, 10677.6681};
  ASSERT_EQ(result.spin_speeds.size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_TRUE(relatively_near(rad_per_s_to_rpm(result.spin_speeds[k]), ross_rpm[k], 2e-7)) << k;
}

}  // namespace
}  // namespace rotor
