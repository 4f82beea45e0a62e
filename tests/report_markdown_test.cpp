// Markdown escaping and the Markdown -> HTML step of the reports (report/report/markdown.hpp).
#include <gtest/gtest.h>

#include "report/markdown.hpp"
#include "support/control_characters.hpp"

namespace rotor::report {
namespace {

TEST(EscapeMarkdown, HtmlBecomesEntities) {
  EXPECT_EQ(escape_markdown("<script>alert(1)</script> & co"),
            "&lt;script&gt;alert(1)&lt;/script&gt; &amp; co");
}

TEST(EscapeMarkdown, MarkdownPunctuationIsLiteral) {
  EXPECT_EQ(escape_markdown("*a* _b_ `c` [d](e) | f ~g~ #h \\"),
            "\\*a\\* \\_b\\_ \\`c\\` \\[d\\](e) \\| f \\~g\\~ \\#h \\\\");
}

TEST(EscapeMarkdown, LineBreaksBecomeSpaces) { EXPECT_EQ(escape_markdown("a\nb\r\nc"), "a b  c"); }

TEST(EscapeMarkdown, EscapedTextRendersAsTheOriginalText) {
  // The round trip through cmark shows the characters themselves, never markup.
  const std::string text = "*not bold* <b>not bold</b> | [not](link)";
  const std::string html = markdown_inline_html(escape_markdown(text));
  EXPECT_EQ(html, "*not bold* &lt;b&gt;not bold&lt;/b&gt; | [not](link)");
}

TEST(MarkdownToHtml, RendersCommonMark) {
  EXPECT_EQ(markdown_to_html("Some *emphasis*.\n"), "<p>Some <em>emphasis</em>.</p>\n");
}

TEST(MarkdownToHtml, RawHtmlAndScriptLinksAreDropped) {
  // Raw HTML is removed (not even cmark's "raw HTML omitted" comment is left), javascript: links
  // lose their target.
  const std::string html =
      markdown_to_html("<script>alert(1)</script>\n\n[x](javascript:alert(2))\n");
  EXPECT_EQ(html, "<p><a href=\"\">x</a></p>\n");
}

TEST(MarkdownInlineHtml, StripsTheParagraph) {
  EXPECT_EQ(markdown_inline_html("a *b*"), "a <em>b</em>");
  // Two paragraphs stay as they are.
  EXPECT_EQ(markdown_inline_html("a\n\nb"), "<p>a</p>\n<p>b</p>");
}

// The reliability review's vectors (F6): definition prose with raw HTML and script links. Each
// must be gone from the Markdown as from the HTML, and the Markdown, rendered, must give the HTML.
struct HostileProse {
  const char* markdown;
  const char* must_not_appear;
};
constexpr HostileProse kHostileProse[] = {
    {"Before <script>alert(1)</script> after.", "<script"},
    {"<script>\nalert(1)\n</script>\n\nAfter.", "alert(1)"},
    {"A picture <img src=x onerror=alert(1)> here.", "onerror"},
    {"<iframe src=\"https://example.com/\"></iframe>\n\nAfter.", "<iframe"},
    {"<style>body{display:none}</style>\n\nAfter.", "display:none"},
    {"See [x](javascript:alert(1)).", "javascript:"},
    {"See [x](JavaScript:alert(1)).", "JavaScript:"},
    // An autolink keeps its text; its target goes (and no '<' is left in the Markdown).
    {"See <javascript:alert(2)>.", "href=\"javascript"},
    {"See <a href=\"javascript:alert(1)\">x</a>.", "href=\"javascript"},
    {"Tab inside: [x](java&#x09;script:alert(1)).", "script:"},
    {"[x](vbscript:msgbox) [y](file:///etc/passwd) ![z](data:text/html,<b>)", "vbscript"},
};

TEST(SanitizeMarkdown, RawHtmlAndUnsafeLinksAreRemovedAsTheHtmlRemovesThem) {
  for (const HostileProse& p : kHostileProse) {
    SCOPED_TRACE(p.markdown);
    const std::string md = sanitize_markdown(p.markdown);
    EXPECT_EQ(md.find(p.must_not_appear), std::string::npos) << md;
    EXPECT_EQ(md.find('<'), std::string::npos) << md;
    EXPECT_EQ(markdown_to_html(p.markdown).find(p.must_not_appear), std::string::npos);
    // report.md shows what report.html shows.
    EXPECT_EQ(markdown_to_html(md), markdown_to_html(p.markdown));
  }
}

TEST(SanitizeMarkdown, SafeProseIsKeptByteForByte) {
  const std::string prose =
      "Some *emphasis*, `code <b>`, [a link](https://example.com/) and &lt;b&gt;.\n"
      "A second line.\n\n- a list\n- ![a figure](figures/fig1.png)\n";
  EXPECT_EQ(sanitize_markdown(prose), prose);
  EXPECT_EQ(sanitize_markdown("![ok](data:image/png;base64,iVBORw0KGgo=)"),
            "![ok](data:image/png;base64,iVBORw0KGgo=)");
}

TEST(SanitizeMarkdown, EscapedAngleBracketsStayText) {
  // Re-rendered after removing the <b>, the entity must not turn back into a tag.
  const std::string md = sanitize_markdown("&lt;script&gt; and \\<img> stay text, <b>x</b> goes");
  EXPECT_EQ(md.find("<b>"), std::string::npos);
  EXPECT_EQ(markdown_inline_html(md), "&lt;script&gt; and &lt;img&gt; stay text, x goes");
}

TEST(MarkdownCodeSpan, ABacktickInTheTextCannotCloseTheSpan) {
  // The review's file name (F7): with a one-backtick fence it closed the span, injecting <img>.
  const std::string name = "x` <img src=x onerror=alert(1)> `.toml";
  const std::string span = markdown_code_span(name);
  EXPECT_EQ(span, "``x` <img src=x onerror=alert(1)> `.toml``");
  EXPECT_EQ(markdown_inline_html(span),
            "<code>x` &lt;img src=x onerror=alert(1)&gt; `.toml</code>");
  EXPECT_EQ(markdown_inline_html(markdown_code_span("a``b```c")), "<code>a``b```c</code>");
  EXPECT_EQ(markdown_inline_html(markdown_code_span("`")), "<code>`</code>");
  EXPECT_EQ(markdown_inline_html(markdown_code_span(" a ")), "<code> a </code>");
  EXPECT_EQ(markdown_code_span("case.toml"), "`case.toml`");
  EXPECT_EQ(markdown_code_span(""), "");
}

TEST(MarkdownCodeSpan, ABlankLineCannotEndTheParagraph) {
  const std::string span = markdown_code_span("a\n\n<script>alert(1)</script>");
  EXPECT_EQ(span.find('\n'), std::string::npos);
  EXPECT_EQ(markdown_inline_html(span), "<code>a  &lt;script&gt;alert(1)&lt;/script&gt;</code>");
}

using rotor::testing::has_control_character;
const std::string& kControls = rotor::testing::kControlCharacters;
const std::string& kReplaced = rotor::testing::kControlCharactersReplaced;

TEST(EscapeMarkdown, ControlCharactersBecomeReplacementCharacters) {
  EXPECT_EQ(escape_markdown(kControls), kReplaced);
  EXPECT_EQ(escape_markdown("a\tb"), "a b");
  // Non-control UTF-8 that shares the lead byte C2 stays (U+00A0 no-break space, U+00B0 °).
  EXPECT_EQ(escape_markdown("\xC2\xA0"
                            "20 \xC2\xB0"
                            "C"),
            "\xC2\xA0"
            "20 \xC2\xB0"
            "C");
}

TEST(MarkdownCodeSpan, ControlCharactersBecomeReplacementCharacters) {
  EXPECT_EQ(markdown_code_span(kControls), "`" + kReplaced + "`");
}

TEST(SanitizeMarkdown, ControlCharactersBecomeReplacementCharactersInBothFormats) {
  const std::string prose = "Prose " + kControls + "\n\nnext\tparagraph\r\n";
  EXPECT_FALSE(has_control_character(sanitize_markdown(prose)));
  EXPECT_FALSE(has_control_character(markdown_to_html(prose)));
  EXPECT_NE(markdown_to_html(prose).find(kReplaced), std::string::npos);
}

}  // namespace
}  // namespace rotor::report
