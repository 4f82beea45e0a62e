// Solves thesis case 2 (cases/thesis/case2-full-2el.toml, given as the only argument) through the
// installed library and checks Thomas (1974) Table 3, ROTOR 2-element column: the midspan major
// semi-axis is 0.15452e-1 in at 5500 rpm and 0.12797e-2 in at 14000 rpm. Tolerance 1.5%, as
// tests/unbalance_response_test.cpp: the table prints five digits, but its inputs (Table 2's
// coefficients) are rounded to 3-4 digits. Exit 0 when both agree, 1 otherwise.
#include <cmath>
#include <complex>
#include <cstdio>

#include "rotor/analysis/orbit.hpp"
#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: thesis_table3 case2-full-2el.toml\n");
    return 2;
  }
  const rotor::Case c = rotor::load_case(argv[1]);
  rotor::UnbalanceResponseSolver solver(c.rotor);
  const double inch = c.units.length;  // [m] per case length unit
  const double table3[][2] = {{5500.0, 0.15452e-1}, {14000.0, 0.12797e-2}};
  int failures = 0;
  for (const auto& [rpm, major_in] : table3) {
    std::complex<double> x, y;
    const rotor::SolveStatus status =
        solver.node_displacement(rotor::rpm_to_rad_per_s(rpm), 1, &x, &y);
    const double major = rotor::whirl_orbit(x, y).major / inch;
    const bool ok =
        status == rotor::SolveStatus::kOk && std::abs(major - major_in) <= 0.015 * major_in;
    std::printf("%.0f rpm: major %.5e in, Table 3 %.5e in: %s\n", rpm, major, major_in,
                ok ? "ok" : "FAIL");
    if (!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
