// The statistics of rotor study against closed forms: the critical speed of an undamped one-mass
// model (thesis appendix C) whose shaft stiffness is normally distributed, the Wilson interval
// against Newcombe's published table, and the sample quantile definition.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "rotor/study/distribution.hpp"
#include "rotor/study/study_file.hpp"
#include "rotor/study/study_run.hpp"
#include "rotor/study/study_summary.hpp"

namespace rotor::study {
namespace {

namespace fs = std::filesystem;

TEST(WilsonInterval, MatchesNewcombesTable) {
  // R. G. Newcombe, "Two-sided confidence intervals for the single proportion: comparison of
  // seven methods", Stat. Med. 17 (1998) 857-872, Table II, method 3 (Wilson score, no
  // continuity correction), printed to 4 decimals: tolerance half a unit of the last one.
  const struct {
    std::size_t r, n;
    double low, high;
  } rows[] = {{81, 263, 0.2553, 0.3662},
              {15, 148, 0.0624, 0.1605},
              {0, 20, 0.0, 0.1611},
              {1, 29, 0.0061, 0.1718}};
  for (const auto& row : rows) {
    const ProportionInterval ci = wilson_interval(row.r, row.n);
    EXPECT_NEAR(ci.low, row.low, 5e-5) << row.r << "/" << row.n;
    EXPECT_NEAR(ci.high, row.high, 5e-5) << row.r << "/" << row.n;
  }
}

TEST(SampleQuantile, InterpolatesOrderStatistics) {
  // Hyndman & Fan definition 7 (R's quantile(type = 7)): h = (n - 1) p.
  const std::vector<double> x = {1.0, 2.0, 3.0, 4.0, 10.0};
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.3), 2.2);
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.9), 7.6);
  EXPECT_DOUBLE_EQ(sample_quantile(x, 1.0), 10.0);
}

// The one-mass model of cases/studies/one-mass-rigid.toml: M = 10 kg, bearings k = 1e7 N/m,
// each shaft half ks. Undamped, its response peak (at the mass) is the critical speed
// Omega = sqrt(2 ks k / ((ks + k) M)) (the two paths of ks and k in series, in parallel;
// appendix C's denominator k^ - r^2 (1 + k^) = 0), in rpm.
// The key summary.json gives the quantile p ("0.05").
std::string fmt_key(double p) {
  std::string s = std::to_string(p);
  while (s.back() == '0') s.pop_back();
  return s;
}

constexpr double kMass = 10.0, kBearing = 1.0e7, kMean = 1.0e6, kSd = 5.0e4;
double critical_rpm(double ks) {
  return std::sqrt(2.0 * ks * kBearing / ((ks + kBearing) * kMass)) * 30.0 / std::numbers::pi;
}
double critical_rpm_slope(double ks) {  // d Omega / d ks, central difference of the closed form
  const double h = 1e-3 * kSd;
  return (critical_rpm(ks + h) - critical_rpm(ks - h)) / (2.0 * h);
}

TEST(StudyStatistics, OneMassCriticalSpeedFollowsTheStiffnessDistribution) {
  constexpr std::size_t n = 2000;
  const fs::path dir = fs::temp_directory_path() / "rotor_study_statistics_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string text = std::string("[study]\ncase = \"") + ROTOR_CASES_DIR +
                           "/studies/one-mass-rigid.toml\"\ndesign = \"random\"\nsamples = 2000\n"
                           "seed = 3\noutputs = [\"peak_speed[1]\"]\n"
                           "[[parameter]]\npath = \"one_mass.ks\"\ndistribution = \"normal\"\n"
                           "mean = 1.0e6\nsd = 5.0e4\n"
                           "[[criterion]]\nname = \"below 4000\"\noutput = \"peak_speed[1]\"\n"
                           "min = 4000.0\n";
  const Study study = parse_study(text, (dir / "study.toml").string());
  run_study_shard(study, {}, dir);
  merge_study(dir);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const nlohmann::json& out = summary["outputs"][0];
  ASSERT_EQ(out["count"].get<std::size_t>(), n);

  // Quantiles: Omega is increasing in ks, so its p-quantile is exactly Omega(mean + sd z_p).
  // A sample quantile of n independent draws has standard error sqrt(p (1 - p) / n) / f(q_p),
  // with f the density of Omega: f = phi(z_p) / (sd Omega'(ks_p)). Tolerance 4 standard errors
  // (the peak itself is refined to far less: 1e-6 relative or better).
  for (double p : {0.05, 0.25, 0.5, 0.75, 0.95}) {
    const double z = normal_quantile(p);
    const double ks = kMean + kSd * z;
    const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    const double se = std::sqrt(p * (1.0 - p) / n) * kSd * critical_rpm_slope(ks) / phi;
    const double sample = out["quantiles"][fmt_key(p)].get<double>();
    EXPECT_NEAR(sample, critical_rpm(ks), 4.0 * se) << "p = " << p;
  }
  // Mean by the delta method to second order, E Omega = Omega(mean) + Omega''(mean) sd^2 / 2
  // (the next term, Omega'''' sd^4 / 8, is ~1e-6 relative at sd / mean = 5 %); standard error
  // of the sample mean sd_Omega / sqrt(n), sd_Omega = Omega'(mean) sd to first order.
  const double h = 1e-2 * kSd;
  const double second =
      (critical_rpm(kMean + h) - 2.0 * critical_rpm(kMean) + critical_rpm(kMean - h)) / (h * h);
  const double sd_omega = critical_rpm_slope(kMean) * kSd;
  EXPECT_NEAR(out["mean"].get<double>(), critical_rpm(kMean) + 0.5 * second * kSd * kSd,
              4.0 * sd_omega / std::sqrt(n));
  // The sample standard deviation: relative standard error 1 / sqrt(2 (n - 1)).
  EXPECT_NEAR(out["sd"].get<double>() / sd_omega, 1.0, 4.0 / std::sqrt(2.0 * (n - 1)));

  // Failure probability P(Omega < 4000 rpm) = Phi((ks* - mean) / sd), ks* = W^2 M k / (2k - W^2 M)
  // the stiffness whose critical speed is W = 4000 rpm; the estimate within 4 binomial standard
  // errors, and its reported interval the Wilson interval of the count.
  const double w = 4000.0 * std::numbers::pi / 30.0;
  const double ks_star = w * w * kMass * kBearing / (2.0 * kBearing - w * w * kMass);
  const double p_exact = normal_cdf((ks_star - kMean) / kSd);
  const nlohmann::json& c = summary["criteria"][0];
  const auto failures = c["failures"].get<std::size_t>();
  EXPECT_NEAR(c["failure_probability"].get<double>(), p_exact,
              4.0 * std::sqrt(p_exact * (1.0 - p_exact) / n));
  const ProportionInterval ci = wilson_interval(failures, n);
  EXPECT_EQ(c["confidence_interval_95"][0].get<double>(), ci.low);
  EXPECT_EQ(c["confidence_interval_95"][1].get<double>(), ci.high);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rotor::study
