#pragma once
// Counter-based random numbers for studies: the number of (seed, sample, parameter) is a pure
// function of the three, so any shard on any machine draws exactly the numbers a local run
// draws, without a generator state to carry or to skip ahead.
#include <cstdint>

namespace rotor::study {

// SplitMix64's output function (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; the finalizer of Stafford's "Mix13"): a bijection of 64-bit words
// whose outputs pass BigCrush when fed a counter.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A 64-bit random word for (seed, sample, stream): three chained SplitMix64 rounds, so that
// neighbouring counters in any of the three give unrelated words.
constexpr std::uint64_t counter_word(std::uint64_t seed,
                                     std::uint64_t sample,
                                     std::uint64_t stream) {
  return splitmix64(splitmix64(splitmix64(seed) ^ sample) ^ (stream * 0xd1b54a32d192ed03ULL));
}

// A uniform number in the open interval (0, 1) from the word's top 53 bits: (k + 0.5) / 2^53,
// never 0 or 1, so every inverse CDF is finite.
constexpr double open_unit(std::uint64_t word) {
  return (static_cast<double>(word >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace rotor::study
