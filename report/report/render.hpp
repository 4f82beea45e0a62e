#pragma once
// Renders a Document through the embedded mustache templates (templates/): report.html (one
// self-contained file: inline CSS, figures as relative links to figures/*.svg) and report.md
// (GitHub-flavoured Markdown, relative links to figures/*.png). The templates hold all report
// text and structure; this file only maps the document onto template data.
#include <kainjow/mustache.hpp>
#include <string>
#include <string_view>

#include "report/document.hpp"

namespace rotor::report {

// Plain text as HTML text or a quoted attribute value, as mustache's {{value}} escapes it (the
// five characters & < > " ' become entities), with every control character other than tab and
// line breaks (C0, DEL, C1, NUL included) replaced by U+FFFD: a NUL is a parse error in HTML.
std::string escape_html(std::string_view text);

std::string render_html(const Document& document);
std::string render_markdown(const Document& document);

// Renders the prose template `name` (a key of embedded_templates(), e.g. "prose/api684") with
// `data` into Markdown: every {{value}} is escaped with escape_markdown, {{{value}}} is inserted
// as it is (for Markdown already built). Throws std::logic_error on a template error (a
// programmer bug: templates are part of the program).
std::string render_prose(std::string_view name, const kainjow::mustache::data& data);

}  // namespace rotor::report
