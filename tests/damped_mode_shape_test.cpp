// Damped mode shapes and their forward/backward content (damped_mode_shape.hpp): an isotropic
// rotor's modes whirl purely forward or purely backward (content 1 or 0, the circle split of
// orbit.hpp), and a Jeffcott rotor's mode has the closed-form shape of the static deflection
// under a midspan point load.
#include "rotor/analysis/damped_mode_shape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "rotor/analysis/eigen_analysis.hpp"
#include "rotor/conventions.hpp"

namespace rotor {
namespace {

Section uniform(double length, double od, double density, int elements) {
  Section s;
  s.length = length;
  s.outer_diameter = od;
  s.area = circular_area(od, 0.0);
  s.second_moment = circular_second_moment(od, 0.0);
  s.material = {"steel", 2.11e11, density, 0.0};
  s.elements = elements;
  return s;
}

Bearing isotropic_bearing(std::size_t node, double k, double c) {
  Bearing b;
  b.node = node;
  b.spin_speeds = {0.0};
  BearingCoefficients row;
  row.stiffness = Eigen::Matrix2d::Identity() * k;
  row.damping = Eigen::Matrix2d::Identity() * c;
  b.coefficients = {row};
  return b;
}

Bearing rigid_bearing(std::size_t node) {
  Bearing b;
  b.node = node;
  b.rigid = true;
  return b;
}

// An isotropic damped rotor with a gyroscopic disk spinning at 5000 rpm: its modes are pure
// circles, the forward ones with content 1 and the backward ones 0 (to 1e-9: the eigenvectors'
// rounding, relative 1e-12 and less, enters squared... plus the isotropy's exactness in the
// assembled matrices), and the content's sign agrees with DampedMode::whirl.
TEST(DampedModeShape, IsotropicRotorModesArePurelyForwardOrBackward) {
  Rotor rotor;
  rotor.sections = {uniform(0.4, 0.05, 7810.0, 4), uniform(0.6, 0.05, 7810.0, 4)};
  rotor.disks = {{1, 15.0, 0.15, 0.28, true, true, 0.0, 0.0}};
  rotor.bearings = {isotropic_bearing(0, 2e7, 1000.0), isotropic_bearing(2, 3e7, 1500.0)};
  const FeAssembler fe(rotor, FeOptions{});
  const DampedModes modes = damped_modes(fe, rpm_to_rad_per_s(5000.0), 6);
  ASSERT_EQ(modes.status, EigenStatus::kOk);
  ASSERT_EQ(modes.modes.size(), 6u);
  int forward = 0, backward = 0;
  for (const DampedMode& mode : modes.modes) {
    const DampedModeShape s = damped_mode_shape(fe.mesh(), mode);
    ASSERT_EQ(s.z.size(), fe.mesh().mesh_node_count());
    if (mode.whirl == Whirl::kForward) {
      EXPECT_NEAR(s.forward_content, 1.0, 1e-9);
      ++forward;
    } else {
      EXPECT_EQ(mode.whirl, Whirl::kBackward);
      EXPECT_NEAR(s.forward_content, 0.0, 1e-9);
      ++backward;
    }
  }
  EXPECT_EQ(forward, 3);
  EXPECT_EQ(backward, 3);
}

// A Jeffcott rotor: a point mass of 10 kg at midspan of a 1 m, 20 mm shaft on rigid supports,
// the shaft 1e-6 as dense as steel (a massless shaft would leave the slopes without inertia).
// Its first mode is the static deflection under a midspan point load,
//   w(z) = (3 L^2 z - 4 z^3) / L^3 (z <= L/2, symmetric), 1 at midspan,
// which cubic beam elements represent exactly; the shaft's mass (1e-7 of the disk's) changes it
// by about that much, so 1e-6. In both planes: the pair of modes at rest is degenerate, so any
// complex combination of the x and y shapes is a mode; |shape| is compared, plane by plane
// normalized at midspan.
TEST(DampedModeShape, JeffcottModeIsTheStaticDeflectionShape) {
  const double length = 1.0;
  Rotor rotor;
  rotor.sections = {uniform(length / 2, 0.02, 7810.0e-6, 8),
                    uniform(length / 2, 0.02, 7810.0e-6, 8)};
  rotor.disks = {{1, 10.0, 0.0, 0.0, false, false, 0.0, 0.0}};
  rotor.bearings = {rigid_bearing(0), rigid_bearing(2)};
  const FeAssembler fe(rotor, FeOptions{});
  const DampedModes modes = damped_modes(fe, 0.0, 2);
  ASSERT_EQ(modes.status, EigenStatus::kOk);
  ASSERT_GE(modes.modes.size(), 1u);
  // The Jeffcott frequency sqrt(48 E I / (m L^3)).
  const double ei = 2.11e11 * circular_second_moment(0.02, 0.0);
  EXPECT_NEAR(modes.modes[0].whirl_frequency,
              std::sqrt(48.0 * ei / (10.0 * length * length * length)),
              1e-6 * std::sqrt(48.0 * ei / (10.0 * length * length * length)));
  const DampedModeShape s = damped_mode_shape(fe.mesh(), modes.modes[0]);
  const std::size_t mid = fe.mesh().mesh_node_of_user[1];
  for (const auto* plane : {&s.x, &s.y}) {
    const std::complex<double> centre = (*plane)[mid];
    if (std::abs(centre) < 1e-3) continue;  // this plane does not move in this mode
    for (std::size_t k = 0; k < s.z.size(); ++k) {
      const double z = std::min(s.z[k], length - s.z[k]);
      const double expected =
          (3.0 * length * length * z - 4.0 * z * z * z) / (length * length * length);
      EXPECT_NEAR(std::abs((*plane)[k] / centre), expected, 1e-6) << s.z[k];
    }
  }
}

}  // namespace
}  // namespace rotor
