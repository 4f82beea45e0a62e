#include "rotor/plot/markup.hpp"

#include <gtest/gtest.h>

#include <string>

#include "rotor/plot/control_characters.hpp"

namespace rotor::plot {
namespace {

TEST(EscapeMarkup, EscapesMarkupCharacters) {
  EXPECT_EQ(escape_markup("a<b & c>d"), "a&lt;b &amp; c&gt;d");
  EXPECT_EQ(escape_markup("\"x\" 'y'"), "&quot;x&quot; &apos;y&apos;");
}

TEST(EscapeMarkup, LeavesPlainAndUtf8TextAlone) {
  EXPECT_EQ(escape_markup("Rotor — case 3, 25 in"), "Rotor — case 3, 25 in");
  EXPECT_EQ(escape_markup(""), "");
}

TEST(EscapeMarkup, ControlCharactersBecomeReplacementCharacters) {
  // A NUL cut a Pango label short (reliability review F19); ESC, DEL and C1 pass GMarkup or
  // blank the label. None reaches the markup raw.
  const std::string text =
      std::string("a") + '\0' + "b\x01" + "c\x1b" + "d\x7f" + "e\xC2\x9B" + "f\ng";
  EXPECT_EQ(escape_markup(text),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD"
            "c\xEF\xBF\xBD"
            "d\xEF\xBF\xBD"
            "e\xEF\xBF\xBD"
            "f\xEF\xBF\xBD"
            "g");
  // U+00B0 shares the lead byte of the C1 controls and stays.
  EXPECT_EQ(escape_markup("20 \xC2\xB0"
                          "C"),
            "20 \xC2\xB0"
            "C");
}

TEST(ReplaceControlCharacters, KeepsOnlyWhatItIsAskedToKeep) {
  EXPECT_EQ(replace_control_characters("a\tb\nc\x1b", "\t\n"), "a\tb\nc\xEF\xBF\xBD");
  EXPECT_EQ(replace_control_characters("\xC2\x80\xC2\x9F\xC2"), "\xEF\xBF\xBD\xEF\xBF\xBD\xC2");
  EXPECT_EQ(control_character_length("x\xC2\x85", 1), 2u);
  EXPECT_EQ(control_character_length("x", 1), 0u);
}

}  // namespace
}  // namespace rotor::plot
