#pragma once

#include <string>
#include <string_view>

namespace rotor::plot {

// Every string a figure draws is Pango markup. Case text (titles from input files, node names)
// must go through this so "&", "<" and ">" (and quotes) show literally instead of breaking or
// injecting markup. A label is one line of text: every control character (C0, DEL, C1; NUL,
// tab and line breaks included) becomes U+FFFD (control_characters.hpp).
std::string escape_markup(std::string_view text);

}  // namespace rotor::plot
