#pragma once
#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// bearings.csv: one row per computed ([[bearing]] type = ...) bearing and speed:
//   bearing,node,type,speed_rpm,status,sommerfeld,eccentricity_ratio,attitude_angle_deg,
//   min_film_thickness,kxx,kxy,kyx,kyy,cxx,cxy,cyx,cyy,friction_power_w,side_flow,message
// in the case's units (film thickness in its length unit, K and C in its stiffness and damping
// units, side flow in length^3/s), friction power in W (0 for the short model, which has no
// friction model here). Status "ok", or "no_equilibrium" with the numbers empty and the reason
// in `message`. Written only when the case has computed bearings.
void write_bearings_csv(const Case& c, const CaseResults& results, const TextSink& sink);

}  // namespace rotor
