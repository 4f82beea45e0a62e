#pragma once
// The design report of one case: the rotor and its model, critical speeds with mode shapes, the
// unbalance response at every station, orbits at the peaks, and the peaks' amplification factors
// and separation margins checked against API 684.
#include "report/definition_report.hpp"
#include "rotor/case.hpp"
#include "rotor/case_results.hpp"

namespace rotor::report {

// `case_file_hash` identifies the case file's version in the report (content_hash of its text).
BuiltReport build_design_report(const Case& c,
                                const CaseResults& results,
                                const std::string& case_file_hash);

}  // namespace rotor::report
