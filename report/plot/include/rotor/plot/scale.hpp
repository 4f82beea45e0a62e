#pragma once

#include <span>

namespace rotor::plot {

enum class ScaleKind { kLinear, kLog10 };

// A closed interval of data values. `lo` may exceed `hi`: the axis then runs backwards.
struct Domain {
  double lo = 0.0;
  double hi = 1.0;
};

// Maps a data domain onto the unit interval: `lo` goes to 0 and `hi` to 1, linearly in the value
// or in its base-10 logarithm. Degenerate domains (zero width, non-positive bounds on a log
// scale) never divide by zero: every value then maps to 0.5, so a caller that skipped
// `nice_domain` still gets a drawable, if uninformative, figure.
class Scale {
 public:
  Scale() = default;
  Scale(Domain domain, ScaleKind kind);

  // NaN for values the scale cannot place (non-finite, or <= 0 on a log scale); callers treat
  // NaN as "lift the pen" so such values become gaps rather than spurious lines.
  double to_unit(double value) const;
  double from_unit(double unit) const;

  // True when `to_unit` gives a finite result for `value`.
  bool accepts(double value) const;

  Domain domain() const { return domain_; }
  ScaleKind kind() const { return kind_; }

 private:
  double transform(double value) const;

  Domain domain_{};
  ScaleKind kind_ = ScaleKind::kLinear;
  double t_lo_ = 0.0;
  double t_span_ = 1.0;
};

// The narrowest axis span, relative to the magnitude of its bounds, that is drawn as asked:
// narrower, tick values a step apart could not be told apart in double precision (which
// resolves about 2.2e-16 of the magnitude). `speeds = [5000, 5000.000000000001]` is one ulp
// wide, a relative span of 1.8e-16.
inline constexpr double kMinRelativeSpan = 1e-12;

// True when [lo, hi] (either order) is finite and at least kMinRelativeSpan x max(|lo|, |hi|)
// wide, so that ticks can be placed in it.
bool resolvable(Domain domain);

// `domain` when it is resolvable; otherwise a span of 2 kMinRelativeSpan x its magnitude around
// its centre (1 around zero), in the same direction. Non-finite bounds are returned unchanged.
Domain widen_to_resolvable(Domain domain);

// A sensible axis range for `values`: NaN and infinities are ignored, and on a log scale so are
// values <= 0. `pad_fraction` widens the data range (in transformed space) before rounding so
// that extremes do not sit on the frame. Linear ranges are rounded outward to a 1-2-5 step;
// log ranges to 1-2-5 mantissas when they span under three decades, else to whole decades.
// With no usable value the result is [0, 1] (linear) or [1, 10] (log); a single value, or a
// range narrower than kMinRelativeSpan of its magnitude, is widened around its centre. The
// result always has lo < hi.
Domain nice_domain(std::span<const double> values, ScaleKind kind, double pad_fraction = 0.0);

}  // namespace rotor::plot
