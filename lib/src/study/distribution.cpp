#include "rotor/study/distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace rotor::study {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double normal_quantile(double p) {
  assert(p > 0.0 && p < 1.0);
  // Acklam (2003), "An algorithm for computing the inverse normal cumulative distribution
  // function": rational approximations in the central region and in the tails.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x = 0.0;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - kLow) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One step of Halley's method on Phi(x) - p (Acklam's refinement): e = Phi(x) - p,
  // u = e sqrt(2 pi) exp(x^2 / 2), x -= u / (1 + x u / 2).
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double Distribution::quantile(double u) const {
  switch (kind) {
    case Kind::kList: {
      const auto n = values.size();
      const auto k = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
      return values[k];
    }
    case Kind::kUniform:
      return low + u * (high - low);
    case Kind::kNormal:
      return mean + sd * normal_quantile(u);
    case Kind::kTruncatedNormal: {
      // Inverse CDF of the normal restricted to [low, high]: Phi^-1(Phi(a) + u (Phi(b) - Phi(a)))
      // in standard units a, b.
      const double fa = normal_cdf((low - mean) / sd);
      const double fb = normal_cdf((high - mean) / sd);
      const double p = fa + u * (fb - fa);
      const double x = mean + sd * normal_quantile(std::clamp(p, 1e-300, 1.0 - 1e-16));
      return std::clamp(x, low, high);
    }
    case Kind::kLogNormal:
      return std::exp(mu + sigma * normal_quantile(u));
  }
  return 0.0;
}

std::string Distribution::describe() const {
  switch (kind) {
    case Kind::kList:
      return fmt::format("list of {} values", values.size());
    case Kind::kUniform:
      return fmt::format("uniform({}, {})", low, high);
    case Kind::kNormal:
      return fmt::format("normal(mean {}, sd {})", mean, sd);
    case Kind::kTruncatedNormal:
      return fmt::format("truncated normal(mean {}, sd {}, in [{}, {}])", mean, sd, low, high);
    case Kind::kLogNormal:
      return fmt::format("log-normal(mu {}, sigma {})", mu, sigma);
  }
  return "";
}

}  // namespace rotor::study
