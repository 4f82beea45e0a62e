#include "rotor/analysis/critical_whirl.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "rotor/analysis/orbit.hpp"

namespace rotor {
namespace {

// |x| and |y| this close (relative) at the largest orbit: neither plane dominates.
constexpr double kEqualPlanes = 1e-6;

}  // namespace

std::string_view to_string(WhirlPlane plane) {
  switch (plane) {
    case WhirlPlane::kX:
      return "x";
    case WhirlPlane::kY:
      return "y";
    case WhirlPlane::kNeither:
      return "";
  }
  return "unknown";
}

CriticalWhirl critical_whirl(const DeflectedShape& shape) {
  CriticalWhirl whirl;
  std::size_t largest = shape.z.size();
  Orbit orbit;
  for (std::size_t i = 0; i < shape.z.size(); ++i) {
    const Orbit o = whirl_orbit(shape.x[i], shape.y[i]);
    if (largest == shape.z.size() || o.major > orbit.major) largest = i, orbit = o;
  }
  if (largest == shape.z.size() || !(orbit.major > 0.0)) return whirl;
  whirl.z = shape.z[largest];
  whirl.direction = orbit.whirl;
  whirl.ratio = whirl_sign(orbit.whirl) * orbit.minor / orbit.major;
  const double x = std::abs(shape.x[largest]), y = std::abs(shape.y[largest]);
  whirl.plane = std::abs(x - y) <= kEqualPlanes * std::max(x, y) ? WhirlPlane::kNeither
                : x > y                                          ? WhirlPlane::kX
                                                                 : WhirlPlane::kY;
  return whirl;
}

DeflectedShape dominant_plane(const DeflectedShape& shape, WhirlPlane plane) {
  if (plane != WhirlPlane::kY) return shape;
  DeflectedShape out = shape;
  for (std::size_t i = 0; i < out.x.size(); ++i)
    out.x[i] = std::complex<double>(0.0, -1.0) * shape.y[i];
  return out;
}

}  // namespace rotor
