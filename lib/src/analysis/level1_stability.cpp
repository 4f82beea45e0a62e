#include "rotor/analysis/level1_stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include "damped_mode_detail.hpp"

namespace rotor {
namespace {

// Modes solved per point: the first forward mode is among the lowest few (its backward partner
// and, at most, a few lower backward modes come first).
constexpr std::size_t kModesSolved = 12;
// Roots this damped are not followed: a heavily damped bearing root (real without cross-coupling,
// e.g. a shaft on soft-mass-free supports) gets an imaginary part from Q alone, a whirl frequency
// near zero and log decrement in the thousands; it decays within a fraction of a cycle and is
// not the rotor mode the screening asks about.
constexpr double kMaxFollowedDampingRatio = 0.9;
// Screening limits (API 617 7th ed. 2.6.5.8): Level II is required below these.
constexpr double kMinThresholdRatio = 2.0;
constexpr double kMinLogDecrement = 0.1;
// Q0 / Q_A at or above which the rotor passes without the experience-plot check.
constexpr double kPassThresholdRatio = 10.0;

// Stage shares of Q: mid-span between the outermost bearings when every stage lies between them
// (API 617: "at the rotor mid-span for between-bearing rotors"), else at the stages themselves
// (overhung: "at the center of gravity of the impeller(s)"), weighted by their q_A.
std::vector<AppliedCrossCoupling> default_placement(const Rotor& rotor,
                                                    const std::vector<CompressorStage>& stages,
                                                    const std::vector<double>& q) {
  const std::vector<double> z = rotor.node_positions();
  double lo = z.back(), hi = z.front();
  for (const Bearing& b : rotor.bearings) {
    lo = std::min(lo, z[b.node]);
    hi = std::max(hi, z[b.node]);
  }
  const bool between = std::all_of(stages.begin(), stages.end(), [&](const CompressorStage& s) {
    return z[s.node] >= lo && z[s.node] <= hi;
  });
  if (between) {
    const double middle = 0.5 * (lo + hi);
    std::size_t nearest = 0;
    for (std::size_t n = 1; n < z.size(); ++n)
      if (std::abs(z[n] - middle) < std::abs(z[nearest] - middle)) nearest = n;
    return {{nearest, 1.0}};
  }
  double total = 0.0;
  for (double v : q) total += v;
  std::map<std::size_t, double> share;  // ascending node
  for (std::size_t i = 0; i < stages.size(); ++i) share[stages[i].node] += q[i] / total;
  std::vector<AppliedCrossCoupling> placement;
  for (const auto& [node, fraction] : share) placement.push_back({node, fraction});
  return placement;
}

double log_decrement_of(const Level1Point& p) { return p.mode.log_decrement; }

bool usable(const Level1Point& p) { return p.status == EigenStatus::kOk && p.found; }

// level1_point(), its eigen solve starting from and updating *krylov (KrylovSize).
Level1Point solve_point(const Rotor& rotor,
                        const FeOptions& options,
                        const std::vector<AppliedCrossCoupling>& placement,
                        double spin_speed,
                        double applied_cross_coupling,
                        detail::KrylovSize* krylov) {
  const Rotor loaded =
      with_applied_cross_coupling(rotor, scaled_placement(placement, applied_cross_coupling));
  const FeAssembler assembler(loaded, options);
  const DampedModes modes = detail::damped_modes(assembler, spin_speed, kModesSolved, krylov);
  Level1Point point;
  point.applied_cross_coupling = applied_cross_coupling;
  point.status = modes.status;
  for (std::size_t m = 0; m < modes.modes.size(); ++m) {
    if (modes.modes[m].whirl == Whirl::kForward &&
        modes.modes[m].damping_ratio < kMaxFollowedDampingRatio) {
      point.found = true;
      point.mode_index = m;
      point.mode = modes.modes[m];
      break;
    }
  }
  return point;
}

}  // namespace

std::string_view to_string(Level1Verdict verdict) {
  switch (verdict) {
    case Level1Verdict::kPass:
      return "pass";
    case Level1Verdict::kLevel2Required:
      return "level_ii_required";
    case Level1Verdict::kRegionCheckRequired:
      return "experience_plot_check_required";
    case Level1Verdict::kNotEvaluated:
      return "not_evaluated";
  }
  return "not_evaluated";
}

double anticipated_cross_coupling(const CompressorStage& stage, double rated_speed) {
  assert(rated_speed > 0.0 && stage.impeller_diameter > 0.0 && stage.restrictive_dimension > 0.0);
  const double torque = stage.power / rated_speed;  // [N m]
  return stage.geometry_factor * torque / (stage.impeller_diameter * stage.restrictive_dimension) *
         stage.density_ratio;
}

std::vector<AppliedCrossCoupling> scaled_placement(const std::vector<AppliedCrossCoupling>& shares,
                                                   double total) {
  std::vector<AppliedCrossCoupling> out = shares;
  for (AppliedCrossCoupling& q : out) q.stiffness *= total;
  return out;
}

Level1Point level1_point(const Rotor& rotor,
                         const FeOptions& options,
                         const std::vector<AppliedCrossCoupling>& placement,
                         double spin_speed,
                         double applied_cross_coupling) {
  return solve_point(rotor, options, placement, spin_speed, applied_cross_coupling, nullptr);
}

Level1Result level1_stability(const Rotor& rotor,
                              const FeOptions& options,
                              const Level1Request& request) {
  assert(!request.stages.empty() && request.points >= 2);
  Level1Result result;
  result.spin_speed = request.spin_speed;
  for (const CompressorStage& s : request.stages) {
    result.stage_cross_coupling.push_back(anticipated_cross_coupling(s, request.spin_speed));
    result.anticipated_cross_coupling += result.stage_cross_coupling.back();
  }
  const double qa = result.anticipated_cross_coupling;
  result.placement = request.node
                         ? std::vector<AppliedCrossCoupling>{{*request.node, 1.0}}
                         : default_placement(rotor, request.stages, result.stage_cross_coupling);
  // Every solve starts from the Krylov size that the first point (Q = 0) needed (KrylovSize:
  // the retries were half the cost), the same on any number of threads.
  detail::KrylovSize krylov;
  const auto solve = [&](double q) {
    detail::KrylovSize start = krylov;
    return solve_point(rotor, options, result.placement, request.spin_speed, q, &start);
  };
  const double top = kPassThresholdRatio * qa;
  result.curve.resize(request.points);
  result.curve[0] = solve_point(rotor, options, result.placement, request.spin_speed, 0.0, &krylov);
  const long points = static_cast<long>(request.points);
  // The points of the curve are independent solves.
#pragma omp parallel for schedule(dynamic)
  for (long k = 1; k < points; ++k)
    result.curve[static_cast<std::size_t>(k)] =
        solve(top * static_cast<double>(k) / static_cast<double>(points - 1));
  result.at_anticipated = solve(qa);

  const bool all_usable = usable(result.at_anticipated) &&
                          std::all_of(result.curve.begin(), result.curve.end(), usable);
  if (!all_usable) {
    result.verdict = Level1Verdict::kNotEvaluated;
    result.reason =
        "an eigen solve failed or found no forward mode: the screening could not be evaluated";
    return result;
  }
  // The first sign change of the log decrement along the curve, refined by the Illinois variant
  // of regula falsi (bracketing: every iterate stays between a stable and an unstable Q).
  if (log_decrement_of(result.curve.front()) < 0.0) {
    result.threshold = 0.0;
    result.at_threshold = result.curve.front();
  } else {
    for (std::size_t k = 1; k < result.curve.size(); ++k) {
      if (log_decrement_of(result.curve[k]) >= 0.0) continue;
      Level1Point a = result.curve[k - 1], b = result.curve[k];
      double fa = log_decrement_of(a), fb = log_decrement_of(b);
      Level1Point best = std::abs(fa) < std::abs(fb) ? a : b;
      int side = 0;
      for (int iteration = 0; iteration < 200; ++iteration) {
        const double qa_ = a.applied_cross_coupling, qb = b.applied_cross_coupling;
        if (fa == 0.0) {
          best = a;
          break;
        }
        double q = (qa_ * fb - qb * fa) / (fb - fa);
        if (!(q > qa_ && q < qb)) q = 0.5 * (qa_ + qb);
        const Level1Point p = solve(q);
        if (!usable(p)) break;
        const double fp = log_decrement_of(p);
        if (std::abs(fp) < std::abs(log_decrement_of(best))) best = p;
        if (std::abs(fp) <= 1e-12 || (qb - qa_) <= 1e-14 * qb) break;
        if (fp >= 0.0) {
          a = p;
          fa = fp;
          if (side == -1) fb *= 0.5;
          side = -1;
        } else {
          b = p;
          fb = fp;
          if (side == +1) fa *= 0.5;
          side = +1;
        }
      }
      result.threshold = best.applied_cross_coupling;
      result.at_threshold = best;
      break;
    }
  }
  const double delta_a = log_decrement_of(result.at_anticipated);
  const std::optional<double> ratio =
      result.threshold ? std::optional(*result.threshold / qa) : std::nullopt;
  const std::string ratio_text = ratio ? fmt::format("Q0/QA = {:.3g}", *ratio)
                                       : fmt::format("Q0/QA > {:g} (no crossing up to {:g} QA)",
                                                     kPassThresholdRatio, kPassThresholdRatio);
  const std::string delta_text = fmt::format("log decrement at QA = {:.3g}", delta_a);
  if ((ratio && *ratio < kMinThresholdRatio) || delta_a < kMinLogDecrement) {
    result.verdict = Level1Verdict::kLevel2Required;
    result.reason = fmt::format(
        "{}, {}: Level II is required (Q0/QA < {:g} or log decrement at "
        "QA < {:g})",
        ratio_text, delta_text, kMinThresholdRatio, kMinLogDecrement);
  } else if (ratio && *ratio < kPassThresholdRatio) {
    result.verdict = Level1Verdict::kRegionCheckRequired;
    result.reason = fmt::format(
        "{}, {}: with {:g} <= Q0/QA < {:g} the standard places the rotor on its experience plot "
        "(critical speed ratio against average gas density); Level II is required in its region "
        "B. That check is not evaluated here",
        ratio_text, delta_text, kMinThresholdRatio, kPassThresholdRatio);
  } else {
    result.verdict = Level1Verdict::kPass;
    result.reason = fmt::format(
        "{}, {}: Level I screening passed (Q0/QA >= {:g}, log decrement "
        "at QA >= {:g})",
        ratio_text, delta_text, kPassThresholdRatio, kMinLogDecrement);
  }
  return result;
}

}  // namespace rotor
