// Finite element unbalance response (lib/include/rotor/analysis/fe_unbalance_response.hpp):
// the same behaviour as the exact method (one test body over both formulations), convergence to
// the exact method at the rate of cubic elements, thesis Table 3's FINITE5 column, and
// `[analysis] model = "fe"` through the case file.
#include "rotor/analysis/fe_unbalance_response.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "rotor/case_results.hpp"
#include "rotor/conventions.hpp"
#include "rotor/io/case_file.hpp"
#include "rotor/io/result_files.hpp"
#include "support/test_support.hpp"

namespace rotor {
namespace {

using rotor::testing::case_path;
using rotor::testing::load_thesis_case;
using rotor::testing::relatively_near;

// The midspan (or any node's) major semi-axis of a formulation at one spin speed.
double major_at(
    const Rotor& rotor, Formulation model, int per_section, std::size_t node, double rpm) {
  std::complex<double> x, y;
  UnbalanceResponseSolver solver =
      model == Formulation::kExact
          ? UnbalanceResponseSolver(rotor)
          : UnbalanceResponseSolver(std::make_shared<FeAssembler>(
                rotor, FeOptions{per_section, BeamTheory::kEulerBernoulli}));
  EXPECT_NE(solver.node_displacement(rpm_to_rad_per_s(rpm), node, &x, &y), SolveStatus::kSingular);
  return whirl_orbit(x, y).major;
}

// A uniform steel shaft on pinned ends, SI (as in unbalance_response_test.cpp).
Rotor pinned_shaft(int sections) {
  constexpr double kLength = 1.2, kDiameter = 0.05;
  Section s;
  s.length = kLength / sections;
  s.outer_diameter = kDiameter;
  s.area = circular_area(kDiameter, 0.0);
  s.second_moment = circular_second_moment(kDiameter, 0.0);
  s.material = {"steel", 2.1e11, 7850.0, 0.0};
  Rotor rotor;
  rotor.sections.assign(sections, s);
  Bearing left, right;
  left.rigid = right.rigid = true;
  right.node = static_cast<std::size_t>(sections);
  rotor.bearings = {left, right};
  rotor.unbalances = {{1, 1e-4, 0.0}};
  return rotor;
}

// One test body, two formulations (Ceres' dense_cholesky_test.cc pattern): the behaviour every
// formulation of the same rotor must share. The FE mesh is 8 elements per section; `tolerance`
// is the formulation's accuracy (exact: rounding; FE: its discretization error, < 1e-4 here).
struct FormulationCase {
  Formulation model;
  double tolerance;
};

class BothFormulations : public ::testing::TestWithParam<FormulationCase> {
 protected:
  UnbalanceResponse response(const Rotor& rotor, const std::vector<double>& speeds) const {
    return GetParam().model == Formulation::kExact
               ? unbalance_response(rotor, speeds)
               : fe_unbalance_response(rotor, {8, BeamTheory::kEulerBernoulli}, speeds);
  }
  std::vector<ResponsePeak> peaks(const Rotor& rotor,
                                  const UnbalanceResponse& r,
                                  std::size_t node) const {
    if (GetParam().model == Formulation::kExact) {
      UnbalanceResponseSolver solver(rotor);
      return response_peaks(solver, r, node);
    }
    return fe_response_peaks(rotor, {8, BeamTheory::kEulerBernoulli}, r, node);
  }
};

// Pinned-pinned resonances at (n pi / L)^2 sqrt(EI / rho A), n = 1, 2, 3.
TEST_P(BothFormulations, PinnedShaftResonatesAtClosedFormFrequencies) {
  const Rotor rotor = pinned_shaft(5);
  const double ei = 2.1e11 * circular_second_moment(0.05, 0.0);
  const double rho_a = 7850.0 * circular_area(0.05, 0.0);
  auto natural = [&](int n) { return std::pow(n * kPi / 1.2, 2) * std::sqrt(ei / rho_a); };
  std::vector<double> speeds;
  for (int i = 0; i <= 2000; ++i) speeds.push_back(1.0 + 1.1 * natural(3) * i / 2000.0);
  const UnbalanceResponse r = response(rotor, speeds);
  const std::vector<ResponsePeak> found = peaks(rotor, r, 2);
  ASSERT_EQ(found.size(), 3u);
  for (int n = 1; n <= 3; ++n) {
    EXPECT_TRUE(relatively_near(found[n - 1].spin_speed, natural(n), GetParam().tolerance))
        << "mode " << n;
    EXPECT_TRUE(found[n - 1].unbounded);
  }
}

// Isotropic bearings: every node whirls in a forward circle (major = minor, whirl +1).
TEST_P(BothFormulations, IsotropicBearingsGiveForwardCircles) {
  Case c = load_thesis_case("case1-b-k1e6");
  const UnbalanceResponse r =
      response(c.rotor, {rpm_to_rad_per_s(2000.0), rpm_to_rad_per_s(9000.0)});
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t node = 0; node < 3; ++node) {
      const Orbit o = r.orbit(k, node);
      EXPECT_NEAR(o.minor, o.major, 1e-9 * o.major);
      EXPECT_EQ(o.whirl, Whirl::kForward);
    }
}

// Thesis test case 2 midspan response at the two speeds of Table 3, against the exact 2-element
// value (the exact method is mesh-independent).
TEST_P(BothFormulations, ThesisCase2MidspanResponse) {
  const Case c = load_thesis_case("case2-full-2el");
  for (double rpm : {5500.0, 14000.0}) {
    const UnbalanceResponse r = response(c.rotor, {rpm_to_rad_per_s(rpm)});
    const double exact = major_at(c.rotor, Formulation::kExact, 0, 1, rpm);
    EXPECT_TRUE(relatively_near(r.orbit(0, 1).major, exact, GetParam().tolerance)) << rpm;
  }
}

INSTANTIATE_TEST_SUITE_P(Formulations,
                         BothFormulations,
                         ::testing::Values(FormulationCase{Formulation::kExact, 1e-6},
                                           FormulationCase{Formulation::kFiniteElement, 1e-4}),
                         [](const auto& info) {
                           return info.param.model == Formulation::kExact ? "exact" : "fe";
                         });

// FE -> exact: with 8 elements per section (16 in all) the midspan response of thesis test cases
// 1 (every support stiffness of Table 1) and 2 (with and without cross-coupling) at 5500 and
// 14000 rpm is within 0.1% of the exact value, and the error falls like h^4 (cubic Hermite
// elements): the observed order log2(e(h) / e(h/2)) between 4 and 8 elements per section lies in
// [3.5, 4.5] (the asymptotic range is reached by 4 elements per section on these shafts).
TEST(FeUnbalanceResponse, ConvergesToTheExactMethodAtFourthOrder) {
  for (const char* name :
       {"case1-b-k1e3", "case1-b-k1e4", "case1-b-k1e5", "case1-b-k1e6", "case1-b-k1e7",
        "case1-b-k1e8", "case2-full-2el", "case2-no-cross-2el"}) {
    const Case c = load_thesis_case(name);
    for (double rpm : {5500.0, 14000.0}) {
      const double exact = major_at(c.rotor, Formulation::kExact, 0, 1, rpm);
      const double e4 =
          std::abs(major_at(c.rotor, Formulation::kFiniteElement, 4, 1, rpm) / exact - 1);
      const double e8 =
          std::abs(major_at(c.rotor, Formulation::kFiniteElement, 8, 1, rpm) / exact - 1);
      EXPECT_LT(e8, 1e-3) << name << " at " << rpm << " rpm";
      const double order = std::log2(e4 / e8);
      EXPECT_GT(order, 3.5) << name << " at " << rpm << " rpm: e4 " << e4 << ", e8 " << e8;
      EXPECT_LT(order, 4.5) << name << " at " << rpm << " rpm: e4 " << e4 << ", e8 " << e8;
    }
  }
}

// Thesis Table 3: FINITE5 (Ruhl's consistent-mass elements) printed 0.14754e-1 in at 5500 rpm
// and 0.13706e-2 in at 14000 rpm for 2, 4 and 6 elements alike. This FE model with 2, 4, 6
// elements is written beside it (fe_table3.log in the test's working folder, and stdout).
// Claims tested: the 2-element model is within 3% of FINITE5 at both speeds (it is the same
// formulation; FINITE5's own input rounding and its identical 2/4/6-element values are not
// reproducible, NOTES.md), and the 2 -> 4 -> 6 element results approach the exact value
// monotonically, as a consistent-mass model does (FINITE5's constant column does not).
TEST(FeUnbalanceResponse, ThesisTable3BesideFinite5) {
  const double finite5[2] = {0.14754e-1, 0.13706e-2};
  const double rpms[2] = {5500.0, 14000.0};
  std::ofstream log("fe_table3.log");
  const std::string header =
      "Thesis Table 3, test case 2 (all eight bearing coefficients), midspan major semi-axis [in]\n"
      "rpm    elements  FE (this)      FINITE5        exact          FE/exact-1   FE/FINITE5-1\n";
  log << header;
  std::cout << header;
  for (int s = 0; s < 2; ++s) {
    double previous_error = 1.0;
    for (int elements : {2, 4, 6}) {
      const Case c = load_thesis_case(fmt::format("case2-full-{}el", elements));
      const double inch = c.units.length;
      const std::size_t midspan = static_cast<std::size_t>(elements / 2);
      const double fe = major_at(c.rotor, Formulation::kFiniteElement, 1, midspan, rpms[s]) / inch;
      const double exact = major_at(c.rotor, Formulation::kExact, 0, midspan, rpms[s]) / inch;
      const std::string line =
          fmt::format("{:<6} {:<9} {:<14.5e} {:<14.5e} {:<14.5e} {:<+12.3e} {:<+12.3e}\n", rpms[s],
                      elements, fe, finite5[s], exact, fe / exact - 1, fe / finite5[s] - 1);
      log << line;
      std::cout << line;
      if (elements == 2) {
        EXPECT_TRUE(relatively_near(fe, finite5[s], 0.03)) << rpms[s];
      }
      const double error = std::abs(fe / exact - 1);
      EXPECT_LT(error, previous_error) << rpms[s] << " rpm, " << elements << " elements";
      previous_error = error;
    }
  }
}

// `[analysis] model = "fe"` in a case file: rotor run's path (run_case, response_csv) gives the
// same columns and, with 8 elements per section, the exact response to 1e-4.
TEST(FeUnbalanceResponse, CaseFileModelFeRunsThroughRunCase) {
  std::ifstream in(case_path("thesis/case2-full-2el.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Case exact_case = parse_case(text, "case2-full-2el.toml");
  text += "\n[analysis]\nmodel = \"fe\"\nelements_per_section = 8\n";
  const Case fe_case = parse_case(text, "case2-fe.toml");
  ASSERT_EQ(fe_case.analysis.model, Formulation::kFiniteElement);
  const CaseResults exact = run_case(exact_case);
  const CaseResults fe = run_case(fe_case);
  ASSERT_EQ(fe.response.spin_speeds.size(), exact.response.spin_speeds.size());
  for (std::size_t k = 0; k < fe.response.spin_speeds.size(); k += 20)
    EXPECT_TRUE(
        relatively_near(fe.response.orbit(k, 1).major, exact.response.orbit(k, 1).major, 1e-4))
        << fe_case.sweep_rpm[k] << " rpm";
  ASSERT_EQ(fe.peaks.size(), exact.peaks.size());
  for (std::size_t p = 0; p < fe.peaks.size(); ++p)
    EXPECT_TRUE(relatively_near(fe.peaks[p].spin_speed, exact.peaks[p].spin_speed, 1e-4));
  const std::string csv = response_csv(fe_case, fe);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "speed_rpm,node,major,minor,angle_deg,whirl,x_re,x_im,y_re,y_im,status");
  EXPECT_NE(summary_json(fe_case, fe).find("\"model\": \"fe\""), std::string::npos);
}

}  // namespace
}  // namespace rotor
