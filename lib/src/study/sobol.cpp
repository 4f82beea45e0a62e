#include "rotor/study/sobol.hpp"

#include <array>
#include <cassert>
#include <vector>

namespace rotor::study {
namespace {

// new-joe-kuo-6.21201, dimensions 2..21: degree s, coefficients a, initial m_1..m_s.
struct Primitive {
  unsigned s;
  unsigned a;
  std::array<std::uint32_t, 7> m;
};
constexpr std::array<Primitive, kSobolMaxDimensions - 1> kJoeKuo = {{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
}};

// Direction numbers V_1..V_32 of every dimension (Joe & Kuo 2008, section 2: V_k = m_k 2^(32-k)
// for k <= s, then the recurrence of the primitive polynomial).
using Directions = std::array<std::array<std::uint32_t, 32>, kSobolMaxDimensions>;
Directions make_directions() {
  Directions v{};
  for (unsigned k = 0; k < 32; ++k) v[0][k] = 1u << (31 - k);
  for (std::size_t d = 1; d < kSobolMaxDimensions; ++d) {
    const Primitive& p = kJoeKuo[d - 1];
    for (unsigned k = 0; k < 32; ++k) {
      if (k < p.s) {
        v[d][k] = p.m[k] << (31 - k);
      } else {
        std::uint32_t x = v[d][k - p.s] ^ (v[d][k - p.s] >> p.s);
        for (unsigned j = 1; j < p.s; ++j)
          if ((p.a >> (p.s - 1 - j)) & 1u) x ^= v[d][k - j];
        v[d][k] = x;
      }
    }
  }
  return v;
}

}  // namespace

std::uint32_t sobol_coordinate(std::uint64_t index, std::size_t dimension) {
  assert(dimension < kSobolMaxDimensions);
  static const Directions directions = make_directions();
  const std::uint64_t gray = index ^ (index >> 1);
  std::uint32_t x = 0;
  for (unsigned k = 0; k < 32; ++k)
    if ((gray >> k) & 1u) x ^= directions[dimension][k];
  return x;
}

}  // namespace rotor::study
