#pragma once
// The first section of a design report: the machine (stations, mass, bearing span), the
// operating range, the model used, and ONE verdict table of every check the case's results
// hold — each mode's separation margin (API 684), the damped modes' stability at the listed
// speeds, the probe amplitude limit A_vl and the clearance checks (API 617), the Level I
// screening — each with its worst case named, then one sentence naming what fails. Built from
// CaseResults only: a number whose status is not ok never shows as a pass.
#include "report/document.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor::report {

// The id of the verdict table in the section (its HTML anchor).
inline constexpr const char* kVerdictTableId = "verdicts";

ReportSection verdict_summary_section(const Case& c, const CaseResults& results);

// The words of the half-power status, for a reader: why an AF is missing.
std::string_view half_power_status_text(HalfPowerBand::Status status);

}  // namespace rotor::report
