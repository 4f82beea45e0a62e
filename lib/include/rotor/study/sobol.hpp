#pragma once
#include <cstddef>
#include <cstdint>

namespace rotor::study {

// Dimensions with direction numbers: S. Joe and F. Y. Kuo, "Constructing Sobol sequences with
// better two-dimensional projections", SIAM J. Sci. Comput. 30 (2008) 2635-2654, file
// new-joe-kuo-6.21201 (dimension 1 is the van der Corput sequence).
inline constexpr std::size_t kSobolMaxDimensions = 21;

// Coordinate `dimension` (0-based, < kSobolMaxDimensions) of Sobol' point `index` in Gray-code
// order (Antonov & Saleev 1979; the order of Joe & Kuo's generator), as a 32-bit fraction:
// the point is value / 2^32. Point 0 is the origin.
std::uint32_t sobol_coordinate(std::uint64_t index, std::size_t dimension);

}  // namespace rotor::study
