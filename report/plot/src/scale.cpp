#include "rotor/plot/scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotor/plot/ticks.hpp"

namespace rotor::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool usable(double v, ScaleKind kind) {
  return std::isfinite(v) && (kind == ScaleKind::kLinear || v > 0.0);
}

// Largest m x 10^e <= v (ceil=false) or smallest >= v (ceil=true) with m in {1, 2, 5}.
double round_mantissa(double v, bool ceil) {
  const double e = std::floor(std::log10(v));
  const double p = std::pow(10.0, e);
  const double m = v / p;
  constexpr double kSteps[] = {1.0, 2.0, 5.0, 10.0};
  constexpr double kTol = 1e-9;
  if (ceil) {
    for (double s : kSteps) {
      if (m <= s * (1.0 + kTol)) return s * p;
    }
    return 10.0 * p;
  }
  for (int i = 3; i >= 0; --i) {
    if (m >= kSteps[i] * (1.0 - kTol)) return kSteps[i] * p;
  }
  return p;
}

Domain nice_linear(double lo, double hi, double pad) {
  if (!resolvable({lo, hi})) {
    // One value, or values closer than doubles can tick: a tenth of the value either side.
    const double c = lo + (hi - lo) / 2.0;
    const double w = c == 0.0 ? 1.0 : std::abs(c) * 0.1;
    lo = c - w;
    hi = c + w;
  } else {
    const double span = hi - lo;
    // Zero is sticky: data starting at 0 (speeds, amplitudes) keeps its axis starting at 0.
    lo = lo >= 0.0 ? std::max(0.0, lo - pad * span) : lo - pad * span;
    hi = hi <= 0.0 ? std::min(0.0, hi + pad * span) : hi + pad * span;
  }
  // About eight steps: rounding outward then wastes at most an eighth of the axis.
  const double step = nice_num((hi - lo) / 8.0, true);
  Domain d{std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
  if (!(d.hi > d.lo)) d = {lo, hi};  // the step underflowed against the magnitude
  return d;
}

Domain nice_log(double lo, double hi, double pad) {
  double l0 = std::log10(lo);
  double l1 = std::log10(hi);
  if (l1 - l0 < 1e-12) {
    // One value: the decade around it, or a decade either side of an exact power of ten.
    const double e = std::floor(l0 + 1e-12);
    if (std::abs(l0 - e) < 1e-9) return {std::pow(10.0, e - 1.0), std::pow(10.0, e + 1.0)};
    return {std::pow(10.0, e), std::pow(10.0, e + 1.0)};
  }
  const double span = l1 - l0;
  l0 -= pad * span;
  l1 += pad * span;
  if (l1 - l0 >= 3.0) {
    return {std::pow(10.0, std::floor(l0 + 1e-9)), std::pow(10.0, std::ceil(l1 - 1e-9))};
  }
  return {round_mantissa(std::pow(10.0, l0), false), round_mantissa(std::pow(10.0, l1), true)};
}

}  // namespace

bool resolvable(Domain d) {
  if (!std::isfinite(d.lo) || !std::isfinite(d.hi)) return false;
  const double magnitude = std::max(std::abs(d.lo), std::abs(d.hi));
  return std::abs(d.hi - d.lo) >= kMinRelativeSpan * magnitude && d.hi != d.lo;
}

Domain widen_to_resolvable(Domain d) {
  if (!std::isfinite(d.lo) || !std::isfinite(d.hi) || resolvable(d)) return d;
  const double c = d.lo + (d.hi - d.lo) / 2.0;
  const double h = c == 0.0 ? 0.5 : kMinRelativeSpan * std::abs(c);
  return d.hi < d.lo ? Domain{c + h, c - h} : Domain{c - h, c + h};
}

Scale::Scale(Domain domain, ScaleKind kind) : domain_(domain), kind_(kind) {
  const double a = transform(domain.lo);
  const double b = transform(domain.hi);
  if (std::isfinite(a) && std::isfinite(b) && a != b) {
    t_lo_ = a;
    t_span_ = b - a;
  } else {
    t_lo_ = std::isfinite(a) ? a - 0.5 : 0.0;
    t_span_ = 0.0;
  }
}

double Scale::transform(double value) const {
  if (!usable(value, kind_)) return kNaN;
  return kind_ == ScaleKind::kLog10 ? std::log10(value) : value;
}

double Scale::to_unit(double value) const {
  const double t = transform(value);
  if (!std::isfinite(t)) return kNaN;
  if (t_span_ == 0.0) return 0.5;
  return (t - t_lo_) / t_span_;
}

double Scale::from_unit(double unit) const {
  const double t = t_lo_ + unit * t_span_;
  return kind_ == ScaleKind::kLog10 ? std::pow(10.0, t) : t;
}

bool Scale::accepts(double value) const { return std::isfinite(to_unit(value)); }

Domain nice_domain(std::span<const double> values, ScaleKind kind, double pad_fraction) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (!usable(v, kind)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return kind == ScaleKind::kLog10 ? Domain{1.0, 10.0} : Domain{0.0, 1.0};
  pad_fraction = std::max(0.0, pad_fraction);
  return kind == ScaleKind::kLog10 ? nice_log(lo, hi, pad_fraction)
                                   : nice_linear(lo, hi, pad_fraction);
}

}  // namespace rotor::plot
