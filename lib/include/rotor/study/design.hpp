#pragma once
// Which parameter values sample i of a study takes. Every design is a pure function of
// (seed, i): no state is carried from sample to sample, so a shard computes its samples without
// the others, and a local run and any split into shards draw the same values.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rotor/study/study_file.hpp"

namespace rotor::study {

// Point `i` (< count) of a random permutation of [0, count) keyed by `key`: a four-round
// Feistel network on the smallest even number of bits holding count, with cycle walking
// (Black & Rogaway, "Ciphers with arbitrary finite domains", CT-RSA 2002), round function
// SplitMix64. O(1) memory, a bijection for every key.
std::uint64_t keyed_permutation(std::uint64_t i, std::uint64_t count, std::uint64_t key);

// The uniform coordinates u in (0, 1) of sample `i`, one per parameter:
// - random: u = counter-based uniform of (seed, i, parameter) (counter_random.hpp);
// - latin_hypercube: u = (pi_d(i) + v) / n with pi_d a keyed permutation per parameter and v a
//   counter-based uniform (McKay, Beckman & Conover, Technometrics 21, 1979): each parameter's
//   n strata hold one sample each;
// - sobol: Sobol' point i + 1 (the origin skipped), digitally shifted by a word of the seed
//   (seed 0: unshifted; a digital shift keeps the net's stratification, Owen 2003), mapped to
//   the centre of its 2^-32 cell;
// - grid: the centre of list entry k of each parameter (quantile then returns entry k).
std::vector<double> unit_coordinates(const Study& study, std::uint64_t i);

// The parameter values of sample `i`: each parameter's quantile of its coordinate.
std::vector<double> sample_values(const Study& study, std::uint64_t i);

}  // namespace rotor::study
