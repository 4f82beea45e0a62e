#pragma once
// Building blocks of the rotors that tests make by hand (SI units throughout).
#include <cstddef>

#include "rotor/model/bearing.hpp"
#include "rotor/model/section.hpp"

namespace rotor::testing {

// A solid steel section (E = 2.1e11 Pa and rho = 7850 kg/m^3 unless given) of `length` and
// `diameter` [m], one element.
inline Section steel_section(double length,
                             double diameter,
                             double youngs_modulus = 2.1e11,
                             double density = 7850.0) {
  Section s;
  s.length = length;
  s.outer_diameter = diameter;
  s.area = circular_area(diameter, 0.0);
  s.second_moment = circular_second_moment(diameter, 0.0);
  s.material = {"steel", youngs_modulus, density, 0.0};
  return s;
}

// An isotropic spring bearing k [N/m] (no damping, no cross-coupling) at user node `node`.
inline Bearing spring_bearing(std::size_t node, double k) {
  Bearing b;
  b.node = node;
  b.spin_speeds = {0.0};
  b.coefficients.resize(1);
  b.coefficients[0].stiffness << k, 0.0, 0.0, k;
  return b;
}

// A rigid support (u = v = 0) at user node `node`.
inline Bearing rigid_bearing(std::size_t node) {
  Bearing b;
  b.node = node;
  b.rigid = true;
  return b;
}

}  // namespace rotor::testing
