#include "rotor/analysis/campbell.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <utility>
#include <vector>

namespace rotor {
namespace {

// A root of f in [a, b] with f(a), f(b) of opposite signs, by the Illinois variant of regula
// falsi (superlinear, and never leaves the bracket), to `tolerance` relative in the argument.
double illinois_root(const std::function<double(double)>& f,
                     double a,
                     double b,
                     double fa,
                     double fb,
                     double tolerance) {
  int side = 0;
  double c = a;
  for (int iteration = 0; iteration < 100; ++iteration) {
    c = (a * fb - b * fa) / (fb - fa);
    if (std::abs(b - a) <= tolerance * std::abs(c)) break;
    const double fc = f(c);
    if (fc == 0.0) break;
    if ((fc > 0.0) == (fb > 0.0)) {
      b = c, fb = fc;
      if (side == -1) fa /= 2.0;
      side = -1;
    } else {
      a = c, fa = fc;
      if (side == +1) fb /= 2.0;
      side = +1;
    }
  }
  return c;
}

constexpr double kRefineTolerance = 1e-10;

// Two modes at neighbouring speeds are the same mode when their shapes' MAC is at least this
// (and no other pairing is better): distinct modes of a rotor have nearly orthogonal shapes.
constexpr double kSameModeMac = 0.5;

// The modal assurance criterion of two shapes, |a^H b|^2 / (|a|^2 |b|^2) (Allemang & Brown
// 1982): 1 for the same shape up to a complex factor, 0 for orthogonal ones.
double modal_assurance(const std::vector<std::complex<double>>& a,
                       const std::vector<std::complex<double>>& b) {
  std::complex<double> ab = 0.0;
  double aa = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    ab += std::conj(a[i]) * b[i];
    aa += std::norm(a[i]);
    bb += std::norm(b[i]);
  }
  return aa > 0.0 && bb > 0.0 ? std::norm(ab) / (aa * bb) : 0.0;
}

// Reorders `modes` so that modes[i] is the mode that previous[i] became: pairs are taken by
// decreasing MAC while it is at least kSameModeMac, and the modes left over (one that entered the
// lowest `modes` as another left) fill the slots left over in ascending frequency. Modes are thus
// followed through crossings of their frequencies, which ranking by frequency would swap. When
// the two speeds keep different numbers of modes (one turned overdamped) the ranking stays.
void follow_modes(const std::vector<DampedMode>& previous, std::vector<DampedMode>& modes) {
  const std::size_t n = modes.size();
  if (previous.size() != n || n < 2) return;
  std::vector<std::vector<double>> mac(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      mac[i][j] = modal_assurance(previous[i].shape, modes[j].shape);
  std::vector<long> slot_of(n, -1), mode_in(n, -1);  // current mode -> slot, slot -> mode
  for (std::size_t pair = 0; pair < n; ++pair) {
    double best = kSameModeMac;
    long bi = -1, bj = -1;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (mode_in[i] < 0 && slot_of[j] < 0 && mac[i][j] > best)
          best = mac[i][j], bi = static_cast<long>(i), bj = static_cast<long>(j);
    if (bi < 0) break;
    mode_in[bi] = bj;
    slot_of[bj] = bi;
  }
  std::size_t next_slot = 0;
  for (std::size_t j = 0; j < n; ++j) {  // `modes` is in ascending frequency
    if (slot_of[j] >= 0) continue;
    while (mode_in[next_slot] >= 0) ++next_slot;
    mode_in[next_slot] = static_cast<long>(j);
    slot_of[j] = static_cast<long>(next_slot);
  }
  std::vector<DampedMode> ordered(n);
  for (std::size_t i = 0; i < n; ++i)
    ordered[i] = std::move(modes[static_cast<std::size_t>(mode_in[i])]);
  modes = std::move(ordered);
}

}  // namespace

std::size_t CampbellDiagram::unstable_point_count() const {
  std::size_t count = 0;
  for (const DampedModes& p : points)
    for (const DampedMode& m : p.modes) count += m.unstable() ? 1 : 0;
  return count;
}

CampbellDiagram campbell_diagram(const Rotor& rotor,
                                 const FeOptions& options,
                                 const std::vector<double>& spin_speeds,
                                 std::size_t modes) {
  CampbellDiagram diagram;
  const FeAssembler assembler(rotor, options);
  diagram.points.resize(spin_speeds.size());
  const long count = static_cast<long>(spin_speeds.size());
#pragma omp parallel for schedule(dynamic)
  for (long k = 0; k < count; ++k)
    diagram.points[k] = damped_modes(assembler, spin_speeds[k], modes);
  for (std::size_t k = 1; k < diagram.points.size(); ++k)
    follow_modes(diagram.points[k - 1].modes, diagram.points[k].modes);

  // The mode of shape `reference` at a speed between grid points (a fresh solve; the mode of
  // largest MAC with it); a zero mode in the rare case that none is left (it turned overdamped),
  // which keeps the bracket valid.
  auto mode_at = [&](const DampedMode& reference, double spin_speed) {
    const DampedModes p = damped_modes(assembler, spin_speed, modes);
    if (p.status != EigenStatus::kOk || p.modes.empty()) return DampedMode{};
    std::size_t best = 0;
    double best_mac = -1.0;
    for (std::size_t j = 0; j < p.modes.size(); ++j) {
      const double mac = modal_assurance(reference.shape, p.modes[j].shape);
      if (mac > best_mac) best_mac = mac, best = j;
    }
    return p.modes[best];
  };
  for (std::size_t i = 0; i + 1 < diagram.points.size(); ++i) {
    const DampedModes& left = diagram.points[i];
    const DampedModes& right = diagram.points[i + 1];
    const std::size_t shared = std::min(left.modes.size(), right.modes.size());
    for (std::size_t mode = 0; mode < shared; ++mode) {
      const DampedMode& reference = left.modes[mode];
      const double a = left.spin_speed, b = right.spin_speed;
      const double fa = left.modes[mode].whirl_frequency - a;
      const double fb = right.modes[mode].whirl_frequency - b;
      if ((fa > 0.0) != (fb > 0.0)) {
        const double speed =
            illinois_root([&](double s) { return mode_at(reference, s).whirl_frequency - s; }, a, b,
                          fa, fb, kRefineTolerance);
        const DampedMode m = mode_at(reference, speed);
        diagram.crossings.push_back({mode, speed, m.whirl, m.log_decrement});
      }
      const double ga = left.modes[mode].log_decrement - kUnstableLogDecrement;
      const double gb = right.modes[mode].log_decrement - kUnstableLogDecrement;
      if (ga >= 0.0 && gb < 0.0) {
        const double speed = illinois_root(
            [&](double s) { return mode_at(reference, s).log_decrement - kUnstableLogDecrement; },
            a, b, ga, gb, kRefineTolerance);
        const DampedMode m = mode_at(reference, speed);
        diagram.instabilities.push_back({mode, speed, m.whirl_frequency, m.whirl, true});
      }
    }
  }
  if (!diagram.points.empty())
    for (std::size_t mode = 0; mode < diagram.points.front().modes.size(); ++mode) {
      const DampedMode& m = diagram.points.front().modes[mode];
      if (m.unstable())
        diagram.instabilities.push_back(
            {mode, diagram.points.front().spin_speed, m.whirl_frequency, m.whirl, false});
    }
  auto by_speed = [](const auto& a, const auto& b) { return a.spin_speed < b.spin_speed; };
  std::stable_sort(diagram.crossings.begin(), diagram.crossings.end(), by_speed);
  std::stable_sort(diagram.instabilities.begin(), diagram.instabilities.end(), by_speed);
  return diagram;
}

}  // namespace rotor
