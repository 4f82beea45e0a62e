#pragma once
// The rotor as drawn: its outline (under mode shapes) and its schematic (thesis Figs. 16, 18,
// 23, 27, 28), in the case's length unit.
#include <string>

#include "rotor/case.hpp"
#include "rotor/plot/rotor_outline.hpp"
#include "rotor/plot/rotor_schematic.hpp"

namespace rotor::figures {

// Sections, disks and bearings of `c` in its length unit. A disk without drawing geometry
// (Disk::diameter 0) is drawn 1.6 times as wide as the widest shaft next to it and a fiftieth
// of the rotor long: a symbol, not a dimension.
plot::RotorOutline rotor_outline(const Case& c);

// The schematic of `c`: outline, node numbers, unbalance arrows with amount and phase, section
// lengths and the overall length. The radial exaggeration is left to rotor::plot
// (schematic_exaggeration), which callers state in the caption.
plot::RotorSchematic rotor_schematic(const Case& c);

// The caption's statement of the drawing's scale for radial exaggeration `factor`:
// "Drawn to scale." or "Lengths to scale; diameters exaggerated 4×."
std::string scale_statement(double factor);

}  // namespace rotor::figures
