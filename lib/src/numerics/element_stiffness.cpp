#include "rotor/numerics/element_stiffness.hpp"

#include <array>
#include <cassert>
#include <cmath>

#include "rotor/conventions.hpp"

namespace rotor {
namespace {

// Below this x the power series are used, above it the cosh-scaled closed forms. At x = 1.5 the
// closed forms lose at most ~ eps / (x^4 / 6) ~ 1e-15 to cancellation and the series need
// fewer than 12 terms.
constexpr double kSeriesLimit = 1.5;
constexpr int kSeriesTerms = 16;  // terms in y = x^4; the last is < 1e-30 at x = 1.5

// The seven frequency functions, divided by the power of x they start with:
//   P1 = 1 - cC = x^4 p1(y)   P2 = cS + sC = x p2(y)   P3 = sS = x^2 p3(y)
//   P4 = s + S  = x   p4(y)   P5 = C - c   = x^2 p5(y) P6 = sC - cS = x^3 p6(y)
//   P7 = S - s  = x^3 p7(y),  y = x^4.
struct FrequencyFunctions {
  double p1, p2, p3, p4, p5, p6, p7;
};

// Taylor coefficients of the seven functions in y, from products of the series of cos, sin,
// cosh and sinh (exact rational arithmetic is not needed: every coefficient is a sum of
// same-signed terms or cancels exactly to zero by symmetry).
struct SeriesCoefficients {
  std::array<std::array<double, kSeriesTerms>, 7> p{};

  SeriesCoefficients() {
    constexpr int kDegree = 4 * kSeriesTerms + 4;
    std::array<double, kDegree + 1> c{}, s{}, ch{}, sh{};
    double factorial = 1.0;
    for (int n = 0; n <= kDegree; ++n) {
      if (n > 0) factorial *= n;
      const double inv = 1.0 / factorial;
      if (n % 2 == 0) {
        c[n] = ((n / 2) % 2 == 0 ? 1.0 : -1.0) * inv;
        ch[n] = inv;
      } else {
        s[n] = (((n - 1) / 2) % 2 == 0 ? 1.0 : -1.0) * inv;
        sh[n] = inv;
      }
    }
    auto product = [&](const auto& a, const auto& b) {
      std::array<double, kDegree + 1> r{};
      for (int i = 0; i <= kDegree; ++i)
        for (int j = 0; i + j <= kDegree; ++j) r[i + j] += a[i] * b[j];
      return r;
    };
    const auto cC = product(c, ch), cS = product(c, sh), sC = product(s, ch), sS = product(s, sh);
    for (int k = 0; k < kSeriesTerms; ++k) {
      p[0][k] = -cC[4 * k + 4];  // 1 - cC: the constant term cancels exactly
      p[1][k] = cS[4 * k + 1] + sC[4 * k + 1];
      p[2][k] = sS[4 * k + 2];
      p[3][k] = s[4 * k + 1] + sh[4 * k + 1];
      p[4][k] = ch[4 * k + 2] - c[4 * k + 2];
      p[5][k] = sC[4 * k + 3] - cS[4 * k + 3];
      p[6][k] = sh[4 * k + 3] - s[4 * k + 3];
    }
  }
};

double horner(const std::array<double, kSeriesTerms>& coefficients, double y) {
  double sum = 0.0;
  for (int k = kSeriesTerms - 1; k >= 0; --k) sum = sum * y + coefficients[k];
  return sum;
}

FrequencyFunctions series_functions(double x) {
  static const SeriesCoefficients kCoefficients;
  const double y = x * x * x * x;
  const auto& p = kCoefficients.p;
  return {horner(p[0], y), horner(p[1], y), horner(p[2], y), horner(p[3], y),
          horner(p[4], y), horner(p[5], y), horner(p[6], y)};
}

// Ratios Fa..Ff (times L^3, L^2, L^3, L^2, L, L) from the frequency functions, all scaled by the
// same factor, so only ratios to P1 matter.
struct Ratios {
  double a, b, c, d, e, f;
};

Ratios series_ratios(double x) {
  const FrequencyFunctions p = series_functions(x);
  return {p.p2 / p.p1, p.p3 / p.p1, p.p4 / p.p1, p.p5 / p.p1, p.p6 / p.p1, p.p7 / p.p1};
}

// The same ratios from cosh-scaled closed forms: every function divided by C = cosh x, with
// 1/C = sech x and S/C = tanh x, so nothing overflows. Returns false when x is at a pole.
bool scaled_ratios(double x, Ratios* ratios) {
  const double c = std::cos(x), s = std::sin(x);
  const double t = std::tanh(x), sech = 1.0 / std::cosh(x);  // sech -> 0 without overflow
  const double delta = sech - c;                             // (1 - c C) / C
  if (std::abs(delta) < 1e-11) return false;
  const double x2 = x * x, x3 = x2 * x;
  ratios->a = x3 * (c * t + s) / delta;
  ratios->b = x2 * (s * t) / delta;
  ratios->c = x3 * (s * sech + t) / delta;
  ratios->d = x2 * (1.0 - c * sech) / delta;
  ratios->e = x * (s - c * t) / delta;
  ratios->f = x * (t - s * sech) / delta;
  return true;
}

Eigen::Matrix4d assemble(const Ratios& r, double length, double bending_stiffness) {
  const double L = length, L2 = L * L, L3 = L2 * L;
  const double a = r.a / L3, b = r.b / L2, c = r.c / L3, d = r.d / L2, e = r.e / L, f = r.f / L;
  Eigen::Matrix4d k;
  k << a, b, -c, d,   //
      b, e, -d, f,    //
      -c, -d, a, -b,  //
      d, f, -b, e;
  return bending_stiffness * k;
}

}  // namespace

double frequency_parameter(double length,
                           double bending_stiffness,
                           double mass_per_length,
                           double whirl_frequency) {
  assert(length > 0 && bending_stiffness > 0 && mass_per_length >= 0);
  const double lambda4 = mass_per_length * whirl_frequency * whirl_frequency / bending_stiffness;
  return length * std::sqrt(std::sqrt(lambda4));
}

Eigen::Matrix4d static_element_stiffness(double length, double bending_stiffness) {
  return assemble({12.0, 6.0, 12.0, 6.0, 4.0, 2.0}, length, bending_stiffness);
}

Eigen::Matrix4d exact_element_stiffness(double length,
                                        double bending_stiffness,
                                        double mass_per_length,
                                        double whirl_frequency) {
  double x = frequency_parameter(length, bending_stiffness, mass_per_length, whirl_frequency);
  if (x < kSeriesLimit) {
    // With x = lambda L the ratios below are Fa L^3 / x^3 ... after the powers of x cancel:
    // Fa = lambda^3 x p2 / (x^4 p1) = p2 / (p1 L^3), and likewise for the others.
    return assemble(series_ratios(x), length, bending_stiffness);
  }
  Ratios r;
  while (!scaled_ratios(x, &r)) x *= 1.0 + 1e-9;  // step off an element pole (see header)
  // Scaled forms carry the powers of x explicitly: Fa L^3 = x^3 (cS + sC) / Delta, etc.
  return assemble(r, length, bending_stiffness);
}

int clamped_clamped_count_below(double x) {
  if (!(x > 0.0)) return 0;
  // floor(x / pi) must fit an int with room for sums over elements; beyond 1e6 modes per element
  // no count is meaningful (and the caller's frequencies are absurd).
  constexpr double kLargestCountedX = 1e6 * kPi;
  if (x > kLargestCountedX) x = kLargestCountedX;
  const int i = static_cast<int>(std::floor(x / kPi));
  const double sign = (1.0 / std::cosh(x) - std::cos(x)) >= 0.0 ? 1.0 : -1.0;  // sgn(1 - cC)
  const double parity = (i % 2 == 0) ? 1.0 : -1.0;
  return i - static_cast<int>((1.0 - parity * sign) / 2.0);
}

}  // namespace rotor
