#pragma once
// Test fixtures for control characters in output (reliability review F19): a string holding
// NUL, SOH, ESC, DEL and the C1 controls U+0085 and U+009B (CSI) between letters, what an escaper
// that replaces each with U+FFFD makes of it, and a detector of any that got through.
#include <string>

namespace rotor::testing {

inline const std::string kControlCharacters =
    std::string("a") + '\0' + "b\x01" + "c\x1b" + "d\x7f" + "e\xC2\x85" + "f\xC2\x9B" + "g";
inline const std::string kControlCharactersReplaced =
    "a\xEF\xBF\xBD"
    "b\xEF\xBF\xBD"
    "c\xEF\xBF\xBD"
    "d\xEF\xBF\xBD"
    "e\xEF\xBF\xBD"
    "f\xEF\xBF\xBD"
    "g";

// Any control character but the tab and line breaks that are whitespace in HTML and Markdown.
inline bool has_control_character(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7f) return true;
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(s[i + 1]) <= 0x9F)
      return true;
  }
  return false;
}

}  // namespace rotor::testing
