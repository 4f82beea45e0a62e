#include "rotor/study/design.hpp"

#include <cassert>

#include "rotor/study/counter_random.hpp"
#include "rotor/study/sobol.hpp"

namespace rotor::study {

std::uint64_t keyed_permutation(std::uint64_t i, std::uint64_t count, std::uint64_t key) {
  assert(i < count);
  unsigned bits = 2;
  while (bits < 64 && (std::uint64_t{1} << bits) < count) bits += 2;
  const unsigned half = bits / 2;
  const std::uint64_t mask = (std::uint64_t{1} << half) - 1;
  std::uint64_t x = i;
  do {  // cycle walking: apply the permutation of [0, 2^bits) until the value is below count
    std::uint64_t left = x >> half;
    std::uint64_t right = x & mask;
    for (std::uint64_t round = 0; round < 4; ++round) {
      const std::uint64_t f = splitmix64(key ^ splitmix64(right + (round << 56))) & mask;
      const std::uint64_t next = left ^ f;
      left = right;
      right = next;
    }
    x = (left << half) | right;
  } while (x >= count);
  return x;
}

std::vector<double> unit_coordinates(const Study& study, std::uint64_t i) {
  const std::size_t d = study.parameters.size();
  std::vector<double> u(d);
  switch (study.design) {
    case Design::kRandom:
      for (std::size_t k = 0; k < d; ++k) u[k] = open_unit(counter_word(study.seed, i, k));
      break;
    case Design::kLatinHypercube:
      for (std::size_t k = 0; k < d; ++k) {
        const std::uint64_t stratum =
            keyed_permutation(i, study.samples, counter_word(study.seed, ~std::uint64_t{0}, k));
        u[k] = (static_cast<double>(stratum) + open_unit(counter_word(study.seed, i, k))) /
               static_cast<double>(study.samples);
      }
      break;
    case Design::kSobol:
      for (std::size_t k = 0; k < d; ++k) {
        const auto shift =
            study.seed == 0
                ? std::uint32_t{0}
                : static_cast<std::uint32_t>(counter_word(study.seed, ~std::uint64_t{0}, k) >> 32);
        u[k] = (static_cast<double>(sobol_coordinate(i + 1, k) ^ shift) + 0.5) * 0x1.0p-32;
      }
      break;
    case Design::kGrid: {
      // Mixed radix, the last parameter fastest (nested loops in the order listed).
      std::uint64_t rest = i;
      for (std::size_t k = d; k-- > 0;) {
        const std::uint64_t n = study.parameters[k].distribution.values.size();
        u[k] = (static_cast<double>(rest % n) + 0.5) / static_cast<double>(n);
        rest /= n;
      }
      break;
    }
  }
  return u;
}

std::vector<double> sample_values(const Study& study, std::uint64_t i) {
  std::vector<double> u = unit_coordinates(study, i);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = study.parameters[k].distribution.quantile(u[k]);
  return u;
}

}  // namespace rotor::study
