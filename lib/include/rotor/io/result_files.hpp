#pragma once
#include <string>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// response.csv: one row per (speed, station), in the case's units:
//   speed_rpm,node,major,minor,angle_deg,whirl,x_re,x_im,y_re,y_im,status
// major/minor semi-axes and x, y amplitudes in the case's length unit, angle of the major axis
// from +x in degrees [0, 180), whirl +1 forward / -1 backward / 0 line or point, nodes 1-based.
// At a singular point the numeric fields are empty and status says "singular" (no NaN or
// infinity is ever written).
std::string response_csv(const Case& c, const CaseResults& results);
// The same text in pieces of about 1 MB, for OutputFolder::write_streamed: memory stays bounded
// for any number of rows.
void write_response_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// summary.json: case name, title, units, program version, sweep, per-speed status counts and
// singular speeds, and the refined response peaks {node, speed_rpm, major, unbounded}
// (major is null, with a note, for an unbounded peak at a singular point).
std::string summary_json(const Case& c, const CaseResults& results);

// Every result file of a case, written into `folder` (not committed), each file streamed so that
// memory stays bounded whatever its size:
//   response.csv            with a [sweep]
//   campbell.csv            with a [campbell] table
//   critical_speed_map.csv  with a [critical_speed_map] table
//   shapes.csv              with critical speeds or [[shape]] speeds (shapes to write)
//   static.csv              with a [static] table (static_file.hpp)
//   response_rates.csv, bearing_forces.csv   with a [sweep] and [output] rates, bearing_forces
//   loads.csv, bearing_loads.csv             with [[shape]] speeds
//   (response_quantity_files.hpp)
//   summary.json            always; it names the files above
// The one writer of result files: `run`, `plot` and `report` all call it, so the three write the
// same result files, byte for byte, from the same results.
void write_result_files(const Case& c, const CaseResults& results, const OutputFolder& folder);

// The program version (git describe at configure time).
std::string program_version();

}  // namespace rotor
