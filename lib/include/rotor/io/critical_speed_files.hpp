#pragma once
#include <string>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// critical_speed_map.csv: one row per (support stiffness, mode) of results.critical_speed_map:
//   stiffness,mode,speed_rpm
// stiffness in the case's stiffness unit (lbf/in or N/m), mode 1-based in ascending speed. The
// map's asymptotes (all bearings rigid; free-free) are in summary.json, "critical_speed_map".
std::string critical_speed_map_csv(const Case& c, const CaseResults& results);
// The same text streamed to `sink` in pieces (OutputFolder::write_streamed).
void write_critical_speed_map_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// shapes.csv: the sampled shapes, one row per point (deflected_shape.hpp):
//   id,z,x_re,x_im,y_re,y_im
// z in the case's length unit. Ids: "critical-<n>" for the mode shape of the n-th critical speed
// (isotropic analysis: normalized to max |x| = 1, forward circular whirl: y = -i x; coupled
// analysis: x = w_x, y = i w_y, critical_speed_shapes in deflected_shape.hpp), and
// "response-<rpm>rpm" (e.g. "response-5500rpm") for the operating deflected shape of the unbalance
// response at a [[shape]] speed, in the case's length unit. A shape that could not be computed (a
// singular undamped response) has no rows; summary.json "shapes" says why.
std::string shapes_csv(const Case& c, const CaseResults& results);
// The same text streamed to `sink` in pieces: memory stays bounded however many shapes.
void write_shapes_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// The ids above.
std::string critical_shape_id(std::size_t mode_index);  // 0-based index -> "critical-1"
std::string response_shape_id(double rpm);              // 5500 -> "response-5500rpm"

// True when results hold anything for the two files above.
bool has_critical_speed_map(const CaseResults& results);
bool has_shapes(const CaseResults& results);

}  // namespace rotor
