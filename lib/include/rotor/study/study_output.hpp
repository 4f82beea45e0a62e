#pragma once
// The quantities a study collects from each sample's results (CaseResults, run_case).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/io/input_error.hpp"

namespace rotor::study {

// One output column, written `quantity[n]` (docs/study.md):
// - critical_speed[n]: the n-th critical speed [rpm] (the case's [critical_speeds]);
// - peak_speed[s], peak_amplitude[s]: the speed [rpm] and major semi-axis [case length unit] of
//   the highest response peak at user node s (1-based); an unbounded (undamped) peak has no
//   amplitude;
// - amplification_factor[s]: that peak's AF (half-power band, API 684);
// - separation_margin[s], required_margin[s], margin_excess[s]: its API 684 separation margin
//   from the [operating] range, the margin required, and their difference [%] (>= 0 passes;
//   a critically damped peak, AF < 2.5, requires none).
struct StudyOutput {
  enum class Quantity {
    kCriticalSpeed,
    kPeakSpeed,
    kPeakAmplitude,
    kAmplificationFactor,
    kSeparationMargin,
    kRequiredMargin,
    kMarginExcess
  };
  Quantity quantity = Quantity::kCriticalSpeed;
  std::size_t index = 1;  // mode number or user node, 1-based
  std::string name;       // as written: the column name
  SourceLocation where;   // in the study file
};

// Parses `text`; InputError at `where` when it names no output.
StudyOutput parse_study_output(const std::string& text, const SourceLocation& where);

// InputError at the output's place in the study file when the base case `c` cannot produce it
// in any sample (no [critical_speeds], no [sweep], a node beyond the rotor's, no [operating]).
void check_output(const StudyOutput& output, const Case& c);

// `c` reduced to what `outputs` read: no Campbell diagram, shapes, statics, stability, maps,
// unbalance cases, probe checks or bearing sets; critical speeds only when read; response peaks
// only at the nodes read. A sample computes nothing it does not report.
Case reduce_to_outputs(Case c, const std::vector<StudyOutput>& outputs);

// The output's value in `results` of case `c`, or nullopt (with `why` set) when the results do
// not hold it (no such peak or critical speed, an unbounded amplitude, an AF not found).
std::optional<double> output_value(const StudyOutput& output,
                                   const Case& c,
                                   const CaseResults& results,
                                   std::string& why);

}  // namespace rotor::study
