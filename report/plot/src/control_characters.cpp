#include "rotor/plot/control_characters.hpp"

namespace rotor::plot {

std::size_t control_character_length(std::string_view text, std::size_t i, std::string_view keep) {
  if (i >= text.size()) return 0;
  const auto byte = static_cast<unsigned char>(text[i]);
  if (byte < 0x20 || byte == 0x7F) return keep.find(text[i]) == std::string_view::npos ? 1 : 0;
  if (byte == 0xC2 && i + 1 < text.size()) {
    const auto next = static_cast<unsigned char>(text[i + 1]);
    if (next >= 0x80 && next <= 0x9F) return 2;
  }
  return 0;
}

std::string replace_control_characters(std::string_view text, std::string_view keep) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (const std::size_t n = control_character_length(text, i, keep); n > 0) {
      out += kReplacementCharacter;
      i += n;
    } else {
      out += text[i++];
    }
  }
  return out;
}

}  // namespace rotor::plot
