#pragma once
// The rotor every benchmark measures: a realistic stepped steel shaft on two cross-coupled,
// damped fluid-film bearings with three gyroscopic disks, meshed into a chosen number of elements.
// bench/cases/rotor-1000.toml is the same model at 1000 elements, for `rotor run` measurements.
#include <cstddef>
#include <vector>

#include "rotor/model/rotor.hpp"

namespace rotor::bench {

// The benchmark rotor with `elements` shaft elements (>= 1): min(20, elements) sections of
// 0.1 m, each divided into elements / sections equal elements (`elements` must be a multiple of
// the section count when above 20). Elements inside one section share (L, EI, rho A), as in any
// real model whose sections are subdivided for mode-shape resolution. The exact path solves it
// on one element per section (mesh.hpp, Discretization::kSections); the finite element path on
// all `elements`.
Rotor benchmark_rotor(std::size_t elements);

// The same shaft with every element its own section (distinct diameters along a taper), the
// worst case for per-section caching of element functions.
Rotor tapered_rotor(std::size_t elements);

// `points` spin speeds evenly spaced from 100 rpm to 30000 rpm [rad/s]; they cross the first
// several critical speeds of the benchmark rotor.
std::vector<double> benchmark_speeds(std::size_t points);

// A mid-range spin speed [rad/s] (9000 rpm) for single-point benchmarks.
double benchmark_speed();

}  // namespace rotor::bench
