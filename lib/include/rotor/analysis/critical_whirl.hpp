#pragma once
#include <string_view>

#include "rotor/analysis/deflected_shape.hpp"
#include "rotor/analysis/whirl.hpp"

namespace rotor {

// The plane whose motion dominates a mode.
enum class WhirlPlane {
  kX,
  kY,
  kNeither,  // |x| and |y| equal to 1e-6 at the largest orbit: circular whirl
};

// "x", "y", "" (neither)
std::string_view to_string(WhirlPlane plane);

struct CriticalWhirl {
  // The way the mode whirls, from its mode shape (critical_speed_shapes): kPlanar = one plane
  // alone (anisotropic bearings, no gyroscopic coupling).
  Whirl direction = Whirl::kForward;
  // Signed ellipticity minor / major semi-axis of the orbit at the sampled point of largest
  // orbit (largest major semi-axis): +1 circular forward, -1 circular backward, 0 linear, in
  // between elliptical. The orbit's direction may change along the rotor; this is where the
  // rotor moves most.
  double ratio = 1.0;
  // The plane of the larger semi-axis at that point (x or y: the ellipses of the coupled
  // analysis have their axes along x and y, critical_speeds.hpp).
  WhirlPlane plane = WhirlPlane::kNeither;
  double z = 0.0;  // where that point is [m]
};

// The whirl of `shape` at its point of largest orbit (whirl_orbit, orbit.hpp: the split into a
// forward and a backward circle, |R_f| vs |R_b|); direction kLinear when the orbit degenerates to
// a line there (|R_f| = |R_b| to 1e-12). An empty shape gives the default (forward circular).
CriticalWhirl critical_whirl(const DeflectedShape& shape);

// The shape's motion in `plane` as a one-plane shape in x (what label_mode reads, Re x): for kY,
// x = -i y (the coupled shape's real w_y), y unchanged; otherwise `shape` itself.
DeflectedShape dominant_plane(const DeflectedShape& shape, WhirlPlane plane);

}  // namespace rotor
