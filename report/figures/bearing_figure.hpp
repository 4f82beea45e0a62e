#pragma once
// Bearing coefficients against spin speed (thesis Fig. 29).
#include <cstddef>
#include <vector>

#include "rotor/case.hpp"
#include "rotor/plot/xy_chart.hpp"

namespace rotor::figures {

// Stiffness (upper panel) and damping (lower panel) of bearing `bearing` (index into
// c.rotor.bearings) at `speeds_rpm`, in the case's units; direct terms solid, cross-coupled
// dashed; terms that are zero at every speed are left out.
plot::XYChart bearing_coefficient_chart(const Case& c,
                                        std::size_t bearing,
                                        const std::vector<double>& speeds_rpm);

}  // namespace rotor::figures
