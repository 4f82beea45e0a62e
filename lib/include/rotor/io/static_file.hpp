#pragma once
#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// static.csv ([static]): one row per sample of the static solution (static_solution.hpp), in the
// case's units:
//   z,section,u,v,slope_x,slope_y,moment_x,moment_y,shear_x,shear_y,status
// z, u, v in the length unit, slopes in rad, moments in force x length, shears in force, sections
// 1-based (an interior node's z appears twice: the end of one section, the start of the next).
// When the solution is singular the numeric fields after `section` are empty.
void write_static_csv(const Case& c, const CaseResults& results, const TextSink& sink);

}  // namespace rotor
