#pragma once
// The direction a node's orbit is travelled in: the one whirl type of orbits, damped modes,
// Campbell crossings and critical speeds.
#include <string_view>

namespace rotor {

// Forward: from +x toward +y, with the spin (conventions.hpp); backward: against it; planar: a
// straight line (one plane alone, or forward and backward circles of equal radius). The values
// are the sign the result files write (+1, -1, 0) and order backward before forward.
enum class Whirl : int { kBackward = -1, kPlanar = 0, kForward = 1 };

// "forward", "backward", "planar"
std::string_view to_string(Whirl whirl);

// +1 forward, -1 backward, 0 planar: the numeric whirl column of response.csv and campbell.csv,
// and the sign of a signed ellipticity (minor / major semi-axis).
constexpr int whirl_sign(Whirl whirl) { return static_cast<int>(whirl); }

}  // namespace rotor
