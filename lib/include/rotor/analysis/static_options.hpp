#pragma once
// What a case asks of the static analysis ([static]): plain data, without the solver
// (static_solution.hpp), so that the case (rotor/case.hpp) can hold it.
#include <Eigen/Core>
#include <string_view>

namespace rotor {

// What holds the rotor up in the static analysis.
enum class StaticSupports {
  // Each flexible bearing as a spring of its direct stiffness at its lowest table speed (kxx in
  // x, kyy in y: the speed-0 value for a constant bearing, the first row of a tabulated one;
  // cross-coupling left out, so that the planes are independent), rigid bearings rigid.
  kBearings,
  // Every bearing rigid (w = 0): the reactions of the continuous beam on point supports.
  kRigid,
};

std::string_view to_string(StaticSupports supports);  // "bearings", "rigid"

struct StaticOptions {
  // The acceleration of gravity in the lateral plane (x, y) [m/s^2]; its axial component has no
  // lateral effect and is not kept. Default -y at standard gravity.
  Eigen::Vector2d gravity = Eigen::Vector2d(0.0, -9.80665);
  StaticSupports supports = StaticSupports::kBearings;
  // Equal intervals each section is sampled at for the diagrams (>= 1).
  int samples_per_section = 10;
};

}  // namespace rotor
