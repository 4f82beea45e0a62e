#pragma once
#include <cstddef>
#include <string>

#include "rotor/case.hpp"

namespace rotor {

// Limits on what a case may ask for (each rejected above with a message saying so).
inline constexpr std::size_t kMaxSweepPoints = 1'000'000;
inline constexpr std::size_t kMaxElements = 1'000'000;

// Loads and validates a case file. Throws InputError (file:line:column) on any bad input.
Case load_case(const std::string& path);
// The same from text already in memory; `path` is used in messages only.
Case parse_case(const std::string& text, const std::string& path);

}  // namespace rotor
