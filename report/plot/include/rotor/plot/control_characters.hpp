#pragma once
// Control characters in text bound for a document or a figure. Every escaper of the program
// (Pango markup here, HTML and Markdown in the reports) passes text through these, so that no
// C0 or C1 control character, NUL included, reaches an output file raw: a NUL is a parse error
// in HTML and cuts a Pango label short, ESC sequences can drive a terminal showing the file.
#include <cstddef>
#include <string>
#include <string_view>

namespace rotor::plot {

// U+FFFD REPLACEMENT CHARACTER in UTF-8: what a control character is shown as.
inline constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD";

// The length in bytes (1 or 2) of the control character that starts at `text[i]`, or 0 when
// none does: C0 controls U+0000 to U+001F, DEL U+007F, and C1 controls U+0080 to U+009F (UTF-8
// C2 80 to C2 9F). Characters listed in `keep` (ASCII only, such as "\t\n\r") do not count.
std::size_t control_character_length(std::string_view text,
                                     std::size_t i,
                                     std::string_view keep = {});

// `text` with every control character (control_character_length) replaced by U+FFFD.
std::string replace_control_characters(std::string_view text, std::string_view keep = {});

}  // namespace rotor::plot
