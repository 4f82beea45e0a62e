#include "rotor/plot/markup.hpp"

#include "rotor/plot/control_characters.hpp"

namespace rotor::plot {

std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // A label is one line; any other control character (GMarkup rejects most) is shown as
    // U+FFFD rather than cutting the label short or blanking it.
    if (const std::size_t n = control_character_length(text, i); n > 0) {
      out += kReplacementCharacter;
      i += n - 1;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace rotor::plot
