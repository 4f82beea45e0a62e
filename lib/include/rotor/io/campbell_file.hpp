#pragma once
#include <string>

#include "rotor/case.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/output_folder.hpp"

namespace rotor {

// campbell.csv: one row per (spin speed, mode) of results.campbell:
//   spin_rpm,mode,whirl_frequency_rpm,damping_ratio,log_decrement,whirl,status
// mode 1-based in ascending whirl frequency (the damped natural frequency Im lambda), whirl +1
// forward / -1 backward / 0 planar, status "ok" or "unstable" (log decrement below
// kUnstableLogDecrement). A speed whose eigen solve failed has one row with mode and values
// empty and the EigenStatus as status (no NaN or infinity is ever written).
std::string campbell_csv(const Case& c, const CaseResults& results);
// The same text streamed to `sink` in pieces (OutputFolder::write_streamed).
void write_campbell_csv(const Case& c, const CaseResults& results, const TextSink& sink);

}  // namespace rotor
