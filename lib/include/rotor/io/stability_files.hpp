#pragma once
#include <string>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// stability.csv: the damped eigenvalue table and the Level I curve, one row per mode:
//   analysis,speed_rpm,applied_cross_coupling,mode,whirl_frequency_rpm,natural_frequency_rpm,
//   damping_ratio,log_decrement,whirl,status
// analysis "damped": the first [stability] modes at each listed speed (applied_cross_coupling 0);
// analysis "level1": the first forward mode at each applied cross-coupling Q of the Level I
// curve (0 to 10 Q_A, at MCS), then the direct solves at Q_A and at Q0 (the last two rows, when
// present). applied_cross_coupling in the case's stiffness unit (lbf/in or N/m), mode 1-based
// in ascending whirl frequency, whirl "forward"/"backward"/"planar", status "ok", "unstable" (log
// decrement below kUnstableLogDecrement), "no_forward_mode", or the eigen solve's failure
// (numeric fields then empty).
std::string stability_csv(const Case& c, const CaseResults& results);
void write_stability_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// damped_modes.csv: the mode shapes of the "damped" rows of stability.csv at the user nodes:
//   speed_rpm,mode,node,x_re,x_im,y_re,y_im
// complex amplitudes of u and v (q(t) = Re(shape e^{lambda t})), scaled so that the largest
// displacement over the mesh is 1 (dimensionless), nodes 1-based.
std::string damped_modes_csv(const Case& c, const CaseResults& results);
void write_damped_modes_csv(const Case& c, const CaseResults& results, const TextSink& sink);

// True when results hold a stability analysis (the two files above are written).
bool has_stability(const CaseResults& results);

}  // namespace rotor
