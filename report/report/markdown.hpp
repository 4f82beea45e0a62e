#pragma once
// Markdown in the report: escaping plain text into it, cleaning definition prose of what the
// HTML would not show, and turning it into HTML (cmark-gfm).
#include <string>
#include <string_view>

namespace rotor::report {

// Plain text as inline GitHub-flavoured Markdown that shows it literally: HTML's & < > become
// entities (so "<script>" is text, never markup), Markdown punctuation that could start
// emphasis, code, links, tables or escapes (\ ` * _ [ ] | ~ #) is backslash-escaped, line
// breaks and tabs become spaces (a table cell or heading stays one line), and every other
// control character (C0, DEL, C1, NUL included) becomes U+FFFD.
std::string escape_markdown(std::string_view text);

// Plain text as an inline code span showing it literally: fenced with one backtick more than
// its longest run of backticks (CommonMark 6.1), padded with a space when it starts or ends
// with a backtick or a space; line breaks and tabs become spaces (a blank line would end the
// span and the paragraph), other control characters U+FFFD. Empty text gives "".
std::string markdown_code_span(std::string_view text);

// Prose Markdown (a definition's introduction, text, note, assumption, pending) with what
// report.html does not show removed, so report.md shows the same: raw HTML blocks and inline
// HTML are dropped, and links and images with an unsafe URL (javascript:, vbscript:, file:,
// data: other than data:image/png|gif|jpeg|webp, as cmark's safe mode judges them, after
// removing the whitespace and control characters browsers ignore in a URL) lose their URL.
// Control characters other than tab and line breaks become U+FFFD. Prose with none of these
// comes back byte for byte; otherwise the cleaned document is rendered back to CommonMark.
std::string sanitize_markdown(std::string_view markdown);

// CommonMark to HTML, cleaned as sanitize_markdown cleans it (and rendered in cmark's safe mode
// besides), so even trusted text cannot inject markup.
std::string markdown_to_html(std::string_view markdown);

// The same for a one-paragraph inline text: the HTML without the enclosing <p>...</p>.
std::string markdown_inline_html(std::string_view markdown);

}  // namespace rotor::report
