#pragma once
// The Campbell diagram as a chart: damped whirl frequency of every mode against spin speed, in
// rpm, with the synchronous (1x) line across the diagram's speed range.
#include "rotor/analysis/campbell.hpp"
#include "rotor/plot/xy_chart.hpp"

namespace rotor::figures {

// One curve per mode number of `diagram` (modes as followed by campbell_diagram(): a mode keeps
// its number and colour through frequency crossings), a gap where a speed lacks the mode, and the
// dashed 1x line; an empty chart (axes only) for an empty diagram.
plot::XYChart campbell_chart(const CampbellDiagram& diagram);

}  // namespace rotor::figures
