#pragma once
// Renders a Document through the embedded mustache templates (templates/): report.html (one
// self-contained file: inline CSS, figures inside it as data: URIs; or, on request, figures
// linked to figures/*.svg beside it) and report.md (GitHub-flavoured Markdown, relative links to
// figures/*.png). The templates hold all report
// text and structure; this file only maps the document onto template data.
#include <functional>
#include <kainjow/mustache.hpp>
#include <map>
#include <string>
#include <string_view>

#include "report/document.hpp"

namespace rotor::report {

// Plain text as HTML text or a quoted attribute value, as mustache's {{value}} escapes it (the
// five characters & < > " ' become entities), with every control character other than tab and
// line breaks (C0, DEL, C1, NUL included) replaced by U+FFFD: a NUL is a parse error in HTML.
std::string escape_html(std::string_view text);

// How report.html shows its figures. kEmbedded: each figure's SVG inside the file as an <img>
// with a data: URI, so the file makes no request, and can be mailed, archived or printed alone.
// (Not inline <svg>: Cairo draws text as glyph outlines, so inline SVG would not make it
// searchable either, and every figure's ids (glyph0-1, surface1, clip1) would have to be renamed
// not to collide; an <img> is a document of its own, runs no script, and keeps the alt text, the
// sizes and the print rules of the linked form.) kLinked: <img src="figures/<stem>.svg">, the
// files beside report.html (`rotor report --html-links`).
struct HtmlFigures {
  enum class Form { kLinked, kEmbedded };
  Form form = Form::kLinked;
  // kEmbedded: the SVG text of every figure of the document that has an image, by stem (a stem
  // missing here is a programmer bug: std::logic_error).
  std::map<std::string, std::string, std::less<>> svg_by_stem{};
};

std::string render_html(const Document& document, const HtmlFigures& figures = {});
std::string render_markdown(const Document& document);

// Renders the prose template `name` (a key of embedded_templates(), e.g. "prose/api684") with
// `data` into Markdown: every {{value}} is escaped with escape_markdown, {{{value}}} is inserted
// as it is (for Markdown already built). Throws std::logic_error on a template error (a
// programmer bug: templates are part of the program).
std::string render_prose(std::string_view name, const kainjow::mustache::data& data);

}  // namespace rotor::report
