#pragma once
// Result files of the response quantities beyond displacement (docs/case-file.md, [output]
// rates and bearing_forces, and [[shape]]), in the case's units; numbers as "{}" (shortest
// round-trip text), never NaN: a singular speed's numeric fields are empty.
#include <string>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// response_rates.csv ([output] rates = true): per (speed, station) the velocity i Omega q and
// acceleration -Omega^2 q of the synchronous response, and their orbits' major semi-axes
// (Omega and Omega^2 times the displacement's):
//   speed_rpm,node,velocity_major,acceleration_major,vx_re,vx_im,vy_re,vy_im,ax_re,ax_im,ay_re,
//   ay_im,status
// in length/s and length/s^2.
void write_response_rates_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// bearing_forces.csv ([output] bearing_forces = true): per (speed, bearing, in file order) the
// force the bearing transmits to its support, (K + i Omega C) (u, v), and its orbit's major
// semi-axis, in the force unit:
//   speed_rpm,bearing,node,major,fx_re,fx_im,fy_re,fy_im,status
// A rigid bearing's reaction needs the shaft's shear (shaft_loads.hpp): its rows say status
// "rigid" with empty fields; loads.csv gives it at [[shape]] speeds.
void write_bearing_forces_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// loads.csv (with [[shape]] speeds): the bending moment and shear force along the rotor at each
// [[shape]] speed (shaft_loads.hpp gives the sign convention; each user node twice, its left and
// right limit), in force x length and force:
//   id,z,mx_re,mx_im,my_re,my_im,vx_re,vx_im,vy_re,vy_im
// bearing_loads.csv (the same speeds): per bearing the force transmitted, rigid ones included:
//   id,bearing,node,fx_re,fx_im,fy_re,fy_im
// id is the shape's (shapes.csv, "response-<rpm>rpm"); a singular speed has no rows.
void write_loads_csv(const Case& c, const CaseResults& results, const TextSink& sink);
void write_bearing_loads_csv(const Case& c, const CaseResults& results, const TextSink& sink);

}  // namespace rotor
