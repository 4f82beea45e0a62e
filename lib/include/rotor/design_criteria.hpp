#pragma once
#include <string>
#include <vector>

#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor {

// One design criterion of a case's results that fails, in words with its numbers in the case's
// units (for stderr and a CI log).
struct CriterionFailure {
  std::string criterion;  // "separation margin", "amplitude limit", "clearance", "Level I"
  std::string message;
};

// Every failing design criterion of `results` (run_case of `c`), nominal bearings first, then each
// bearing set (prefixed "bearing set 'name': "):
// - an API 684 separation margin below the required one (a peak whose amplification factor is
//   unknown is not a failure: it has no margin to meet);
// - a probe's largest peak-to-peak reading over the operating range above A_vl (API 684);
// - a clearance's largest response above 75 % of the radial clearance, unscaled or scaled by Scc;
// - the API 617 Level I screening asking for a Level II analysis (Q0/Q_A < 2 or log decrement
//   at Q_A < 0.1). "Region check required" is not counted: the program does not evaluate the
//   experience plot, so it cannot say the criterion fails.
// Checks that could not be made (status uncertain or not evaluated) are not failures; they are
// warned about by the run (exit code 3).
std::vector<CriterionFailure> failed_criteria(const Case& c, const CaseResults& results);

}  // namespace rotor
