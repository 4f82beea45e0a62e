#pragma once
// The distributions of a study's parameters, each drawn by its inverse CDF (quantile function)
// of a uniform number in (0, 1): the same transform serves random sampling, Latin hypercube
// strata and Sobol' points, and is written here rather than taken from <random>, whose
// distributions differ between standard library versions.
#include <string>
#include <vector>

namespace rotor::study {

// The standard normal CDF Phi(x) = erfc(-x / sqrt 2) / 2.
double normal_cdf(double x);

// The standard normal quantile Phi^-1(p), 0 < p < 1: P. J. Acklam's rational approximation
// (2003, relative error 1.15e-9) refined by one Halley step on erfc, after which it is exact to
// a few ulp (Acklam's own note on the refinement).
double normal_quantile(double p);

// What a parameter's values are drawn from. Values in the case file's own units (the parameter
// overrides the case's value at its path). `values` for kList (drawn with equal probability,
// and taken in turn by a full-grid design).
struct Distribution {
  enum class Kind { kList, kUniform, kNormal, kTruncatedNormal, kLogNormal };
  Kind kind = Kind::kList;
  std::vector<double> values;  // kList
  double low = 0.0;            // kUniform, kTruncatedNormal: the support [low, high]
  double high = 0.0;
  double mean = 0.0;  // kNormal, kTruncatedNormal: of the (untruncated) normal
  double sd = 0.0;
  double mu = 0.0;  // kLogNormal: mean and sd of the logarithm of the value
  double sigma = 0.0;

  // The value at cumulative probability u, 0 < u < 1.
  double quantile(double u) const;
  // One phrase for the summary, e.g. "normal(mean 2.2e7, sd 1.1e6)".
  std::string describe() const;
};

}  // namespace rotor::study
