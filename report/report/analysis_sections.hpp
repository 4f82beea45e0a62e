#pragma once
// The design report's sections of the lateral study's analyses (docs/case-file.md): statics,
// stability (damped modes), the Level I screening, the unbalance cases at the probes and the
// clearance checks. Each is added only when the case has its analysis; each reads CaseResults
// only. Numbers are in the case's units (amplitudes at probes and clearances in µm for SI cases,
// mil for US ones, as API 617 states its limits).
#include <string>
#include <vector>

#include "report/document.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor::report {

// Appends to `doc` the sections of the analyses `c` asks for, in the order statics, stability,
// Level I, unbalance cases, clearance checks.
void append_analysis_sections(Document& doc, const Case& c, const CaseResults& results);

// The instability caveat of `results` in one paragraph of Markdown (empty when nothing is
// unstable): the Campbell diagram's onsets and unstable damped modes at the listed speeds.
std::string instability_caveat(const Case& c, const CaseResults& results);

}  // namespace rotor::report
