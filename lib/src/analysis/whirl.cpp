#include "rotor/analysis/whirl.hpp"

namespace rotor {

std::string_view to_string(Whirl whirl) {
  switch (whirl) {
    case Whirl::kForward:
      return "forward";
    case Whirl::kBackward:
      return "backward";
    case Whirl::kPlanar:
      return "planar";
  }
  return "unknown";
}

}  // namespace rotor
