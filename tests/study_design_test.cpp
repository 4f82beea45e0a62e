// Designs and distributions of rotor study (lib/include/rotor/study/): the inverse normal CDF
// against tabulated quantiles and its own CDF, Sobol' points against the sequence Joe & Kuo's
// generator prints and against the (0, m, 2)-net property, Latin hypercube strata, the keyed
// permutation, and the counter-based independence from sample order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "rotor/study/counter_random.hpp"
#include "rotor/study/design.hpp"
#include "rotor/study/distribution.hpp"
#include "rotor/study/sobol.hpp"

namespace rotor::study {
namespace {

TEST(NormalQuantile, MatchesTabulatedQuantiles) {
  // Abramowitz & Stegun (1964) Table 26.5 / the usual 16-digit values of Phi^-1; Acklam's
  // approximation refined by one Halley step is good to ~1e-15 relative.
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.95), 1.6448536269514722, 1e-14);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167813, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-11);
}

TEST(NormalQuantile, InvertsTheCdfAcrossTheRange) {
  // Phi is computed independently from erfc; Phi(Phi^-1(p)) = p to rounding, in the tails too.
  for (double p : {1e-300, 1e-50, 1e-12, 1e-6, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97575,
                   0.99, 1.0 - 1e-6, 1.0 - 1e-12}) {
    const double x = normal_quantile(p);
    EXPECT_NEAR(normal_cdf(x) / p, 1.0, 1e-12) << p;
  }
}

TEST(Distribution, QuantilesOfEachKind) {
  Distribution uniform{Distribution::Kind::kUniform, {}, 2.0, 6.0};
  EXPECT_DOUBLE_EQ(uniform.quantile(0.25), 3.0);
  Distribution normal;
  normal.kind = Distribution::Kind::kNormal;
  normal.mean = 10.0;
  normal.sd = 2.0;
  EXPECT_NEAR(normal.quantile(0.975), 10.0 + 2.0 * 1.959963984540054, 1e-13);
  Distribution truncated = normal;
  truncated.kind = Distribution::Kind::kTruncatedNormal;
  truncated.low = 10.0;  // the upper half: its median is the untruncated 75 % quantile
  truncated.high = 1e9;
  EXPECT_NEAR(truncated.quantile(0.5), 10.0 + 2.0 * 0.6744897501960817, 1e-12);
  for (double u : {1e-9, 0.3, 1.0 - 1e-9}) EXPECT_GE(truncated.quantile(u), 10.0);
  Distribution lognormal;
  lognormal.kind = Distribution::Kind::kLogNormal;
  lognormal.mu = std::log(5.0);
  lognormal.sigma = 0.3;
  EXPECT_NEAR(lognormal.quantile(0.5), 5.0, 1e-14);  // the median is exp(mu)
  Distribution list;
  list.values = {1.0, 2.0, 3.0};
  EXPECT_EQ(list.quantile(0.1), 1.0);
  EXPECT_EQ(list.quantile(0.5), 2.0);
  EXPECT_EQ(list.quantile(0.99), 3.0);
}

TEST(Sobol, FirstPointsAreThoseOfJoeKuosGenerator) {
  // Points 0..7 of dimensions 1-3 as printed by Joe & Kuo's sobol.cc (and scipy.stats.qmc.Sobol
  // with scramble=False), Gray-code order.
  const double expected[8][3] = {{0, 0, 0},
                                 {0.5, 0.5, 0.5},
                                 {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75},
                                 {0.375, 0.375, 0.625},
                                 {0.875, 0.875, 0.125},
                                 {0.625, 0.125, 0.875},
                                 {0.125, 0.625, 0.375}};
  for (int i = 0; i < 8; ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(sobol_coordinate(i, d) * 0x1.0p-32, expected[i][d]) << i << " " << d;
}

TEST(Sobol, EveryPairOfDimensionsIsStratifiedInOneDimension) {
  // Each coordinate of the first 2^m points takes each of the 2^m cells [k 2^-m, (k+1) 2^-m)
  // exactly once (a (0, m, 1)-net), for every dimension; dimensions 1 and 2 form a
  // (0, m, 2)-net: every elementary box of area 2^-m holds exactly one point.
  constexpr int m = 10;
  constexpr std::uint64_t n = 1u << m;
  for (std::size_t d = 0; d < kSobolMaxDimensions; ++d) {
    std::set<std::uint32_t> cells;
    for (std::uint64_t i = 0; i < n; ++i) cells.insert(sobol_coordinate(i, d) >> (32 - m));
    EXPECT_EQ(cells.size(), n) << "dimension " << d + 1;
  }
  for (int a = 0; a <= m; ++a) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> boxes;
    for (std::uint64_t i = 0; i < n; ++i)
      boxes.insert({a ? sobol_coordinate(i, 0) >> (32 - a) : 0,
                    m - a ? sobol_coordinate(i, 1) >> (32 - (m - a)) : 0});
    EXPECT_EQ(boxes.size(), n) << "boxes 2^-" << a << " x 2^-" << m - a;
  }
}

TEST(KeyedPermutation, IsABijectionForAnyCountAndKey) {
  for (std::uint64_t count : {1u, 2u, 3u, 7u, 100u, 1000u, 4097u})
    for (std::uint64_t key : {0u, 1u, 12345u}) {
      std::set<std::uint64_t> images;
      for (std::uint64_t i = 0; i < count; ++i) {
        const std::uint64_t j = keyed_permutation(i, count, key);
        EXPECT_LT(j, count);
        images.insert(j);
      }
      EXPECT_EQ(images.size(), count);
    }
}

Study study_of(Design design, std::size_t samples, std::size_t parameters) {
  Study s;
  s.design = design;
  s.samples = samples;
  s.seed = 7;
  for (std::size_t k = 0; k < parameters; ++k) {
    Parameter p;
    p.distribution.kind = Distribution::Kind::kUniform;
    p.distribution.low = 0.0;
    p.distribution.high = 1.0;
    s.parameters.push_back(p);
  }
  return s;
}

TEST(Design, LatinHypercubeHasOneSampleInEachStratum) {
  const Study s = study_of(Design::kLatinHypercube, 500, 4);
  for (std::size_t k = 0; k < 4; ++k) {
    std::set<long> strata;
    for (std::size_t i = 0; i < s.samples; ++i) {
      const double u = unit_coordinates(s, i)[k];
      ASSERT_GT(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<long>(std::floor(u * 500.0)));
    }
    EXPECT_EQ(strata.size(), 500u);
  }
}

TEST(Design, RandomCoordinatesHaveUniformMoments) {
  // Mean 1/2 and variance 1/12 of U(0,1); with n = 20000 the standard error of the mean is
  // sqrt(1/12/n) = 0.002, of the variance about 0.0006: 5 standard errors.
  const Study s = study_of(Design::kRandom, 20000, 3);
  for (std::size_t k = 0; k < 3; ++k) {
    double sum = 0.0, squares = 0.0;
    for (std::size_t i = 0; i < s.samples; ++i) {
      const double u = unit_coordinates(s, i)[k];
      sum += u;
      squares += u * u;
    }
    const double mean = sum / 20000.0;
    EXPECT_NEAR(mean, 0.5, 0.01);
    EXPECT_NEAR(squares / 20000.0 - mean * mean, 1.0 / 12.0, 0.003);
  }
}

TEST(Design, GridRunsEveryCombinationOnce) {
  Study s = study_of(Design::kGrid, 12, 2);
  s.parameters[0].distribution = {Distribution::Kind::kList, {1.0, 2.0, 3.0}};
  s.parameters[1].distribution = {Distribution::Kind::kList, {10.0, 20.0, 30.0, 40.0}};
  std::set<std::vector<double>> seen;
  for (std::size_t i = 0; i < 12; ++i) seen.insert(sample_values(s, i));
  EXPECT_EQ(seen.size(), 12u);
  EXPECT_EQ(sample_values(s, 0), (std::vector<double>{1.0, 10.0}));
  EXPECT_EQ(sample_values(s, 1), (std::vector<double>{1.0, 20.0}));  // the last fastest
  EXPECT_EQ(sample_values(s, 11), (std::vector<double>{3.0, 40.0}));
}

TEST(Design, SampleValuesDependOnlyOnSeedAndIndex) {
  for (Design d : {Design::kRandom, Design::kLatinHypercube, Design::kSobol}) {
    const Study s = study_of(d, 100, 3);
    std::vector<std::vector<double>> forward, backward(100);
    for (std::size_t i = 0; i < 100; ++i) forward.push_back(sample_values(s, i));
    for (std::size_t i = 100; i-- > 0;) backward[i] = sample_values(s, i);
    EXPECT_EQ(forward, backward);
    Study other = s;
    other.seed = 8;
    EXPECT_NE(sample_values(other, 5), sample_values(s, 5)) << to_string(d);
  }
}

}  // namespace
}  // namespace rotor::study
