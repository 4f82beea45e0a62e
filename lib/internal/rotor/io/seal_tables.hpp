#pragma once
// [[seal]] and [[point_mass]] of a case file (docs/case-file.md): the non-support point
// elements. Read after [[bearing]], by the case loader.
#include <toml++/toml.h>

#include "rotor/io/case_file.hpp"

namespace rotor {

// [[seal]]: node, name, the coefficients of a bearing (k or kxx ... kyy, c or cxx ... cyy, or
// omega_cxx ...; speeds; extrapolate) and added mass mxx, mxy, myx, myy (or m for mxx = myy)
// [case mass unit]. No rigid seal; direct added mass >= 0. Appends to c.rotor.seals, checks its
// tables cover c.sweep_rpm as bearings' must (call after the sweep is read).
void read_seal_tables(const toml::table& root, const std::string& file, Case& c);

// [[point_mass]]: node and mass (or weight): a mass without rotary inertia, added to
// c.rotor.disks as a Disk with rotary_inertia = false (disk.hpp), after the [[disk]] entries.
void read_point_mass_tables(const toml::table& root, const std::string& file, Case& c);

}  // namespace rotor
