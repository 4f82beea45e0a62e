#include "report/render.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "report/data_uri.hpp"
#include "report/markdown.hpp"
#include "report/template_keys.hpp"
#include "report/templates.hpp"
#include "rotor/plot/control_characters.hpp"

namespace rotor::report {
namespace {

using kainjow::mustache::data;
using kainjow::mustache::list;
using kainjow::mustache::mustache;
using kainjow::mustache::partial;

enum class Format { kHtml, kMarkdown };

const std::string& template_text(std::string_view name) {
  const auto& templates = embedded_templates();
  const auto it = templates.find(name);
  if (it == templates.end())
    throw std::logic_error(fmt::format("report template '{}' is not embedded", name));
  return it->second;
}

// Every template under partials/ as a mustache partial named by its file name with '.' -> '_'
// ("partials/figure.html" -> {{> figure_html}}).
const std::vector<std::pair<std::string, std::string>>& partial_templates() {
  static const std::vector<std::pair<std::string, std::string>> partials = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [name, text] : embedded_templates()) {
      if (!name.starts_with("partials/")) continue;
      std::string key = name.substr(9);
      for (char& c : key)
        if (c == '.' || c == '/') c = '_';
      out.emplace_back(std::move(key), text);
    }
    return out;
  }();
  return partials;
}

void add_partials(data& d) {
  for (const auto& [key, text] : partial_templates()) {
    const std::string* body = &text;
    d.set(key, partial([body] { return *body; }));
  }
}

std::string render_template(std::string_view name, const data& d, Format format) {
  const std::string& text = template_text(name);
  // A key the data lacks renders as nothing or as false, silently (the has_operating bug of
  // issue #16): refuse it, so every report a test renders checks its templates' keys.
  if (const std::vector<std::string> unknown =
          unresolved_template_keys(text, d, partial_templates());
      !unknown.empty())
    throw std::logic_error(fmt::format("report template '{}' uses keys its data lack: {}", name,
                                       fmt::join(unknown, ", ")));
  mustache m(text);
  if (!m.is_valid())
    throw std::logic_error(fmt::format("report template '{}': {}", name, m.error_message()));
  if (format == Format::kMarkdown)
    m.set_custom_escape([](const std::string& s) { return escape_markdown(s); });
  else
    m.set_custom_escape([](const std::string& s) { return escape_html(s); });
  std::string out = m.render(d);
  if (!m.is_valid())
    throw std::logic_error(fmt::format("report template '{}': {}", name, m.error_message()));
  return out;
}

// Markdown field -> the template's form of it: HTML from cmark, or the Markdown cleaned of what
// that HTML does not show (raw HTML, unsafe links), so both formats show the same prose.
data markdown_field(const std::string& markdown, Format format) {
  if (markdown.empty()) return data(false);
  return data(format == Format::kHtml ? markdown_to_html(markdown) : sanitize_markdown(markdown));
}

data table_data(const Table& t, Format format) {
  data d;
  d.set("id", t.id);
  d.set("number", t.number);
  d.set("has_number", !t.number.empty());
  d.set("caption", t.caption);
  // A column is right-aligned when any of its cells is numeric.
  std::vector<bool> numeric(t.header.size(), false);
  for (const auto& row : t.rows)
    for (std::size_t j = 0; j < row.size() && j < numeric.size(); ++j)
      if (row[j].numeric) numeric[j] = true;
  list header;
  for (std::size_t j = 0; j < t.header.size(); ++j) {
    data h;
    h.set("text", t.header[j]);
    h.set("numeric", static_cast<bool>(numeric[j]));
    h.set("align", numeric[j] ? "---:" : "---");
    header.push_back(h);
  }
  d.set("header", header);
  list rows;
  for (const auto& row : t.rows) {
    list cells;
    for (const TableCell& cell : row) {
      data c;
      c.set("text", cell.text);
      c.set("numeric", cell.numeric);
      c.set("tone", cell.tone);
      c.set("has_tone", !cell.tone.empty());
      cells.push_back(c);
    }
    data r;
    r.set("cells", cells);
    rows.push_back(r);
  }
  d.set("rows", rows);
  d.set("note", markdown_field(t.note, format));
  return d;
}

// The <img> source of a figure in report.html: figures/<stem>.svg, or its SVG as a data: URI.
std::string html_image_source(const Figure& f, const HtmlFigures& figures) {
  if (figures.form == HtmlFigures::Form::kLinked) return "figures/" + f.stem + ".svg";
  const auto it = figures.svg_by_stem.find(f.stem);
  if (it == figures.svg_by_stem.end())
    throw std::logic_error(fmt::format("report figure '{}' has no SVG to embed", f.stem));
  return data_uri("image/svg+xml", it->second);
}

// `html` is the HTML's figure form; nullptr for Markdown (which links figures/<stem>.png).
data figure_data(const Figure& f, Format format, const HtmlFigures* html) {
  data d;
  d.set("id", f.id);
  d.set("number", f.number);
  d.set("has_number", !f.number.empty());
  d.set("caption", f.caption);
  d.set("has_image", !f.stem.empty());
  d.set("stem", f.stem);
  if (html != nullptr && !f.stem.empty()) d.set("src", html_image_source(f, *html));
  // The SVG is laid out in points (PNG pixels * 72 / 150 dpi); shown at that size in CSS pixels
  // (96 per inch) it prints at 100 %, the size its text was set for.
  d.set("width_css", fmt::format("{:.0f}", f.width_px * 96.0 / 150.0));
  d.set("height_css", fmt::format("{:.0f}", f.height_px * 96.0 / 150.0));
  d.set("note", markdown_field(f.note, format));
  d.set("assumption", markdown_field(f.assumption, format));
  d.set("pending", markdown_field(f.pending, format));
  return d;
}

data document_data(const Document& doc, Format format, const HtmlFigures* html) {
  data d;
  add_partials(d);
  d.set("title", doc.title);
  d.set("subtitle", doc.subtitle);
  d.set("has_subtitle", !doc.subtitle.empty());
  list facts;
  for (const auto& [label, value] : doc.facts) {
    data f;
    f.set("label", label);
    f.set("value", value);
    // Markdown shows a value (a file name, a version) as code: a fence longer than any run of
    // backticks in it, so a backtick in a file name cannot end the span and start markup.
    f.set("value_code", markdown_code_span(value));
    facts.push_back(f);
  }
  d.set("facts", facts);
  list sections, toc;
  for (const ReportSection& s : doc.sections) {
    data entry;
    entry.set("id", s.id);
    entry.set("title", s.title);
    toc.push_back(entry);
    list blocks;
    for (const Block& b : s.blocks) {
      data bd;
      bd.set("is_prose", b.kind == Block::Kind::kProse);
      bd.set("is_figure", b.kind == Block::Kind::kFigure);
      bd.set("is_table", b.kind == Block::Kind::kTable);
      if (b.kind == Block::Kind::kProse) bd.set("prose", markdown_field(b.markdown, format));
      if (b.kind == Block::Kind::kFigure) bd.set("figure", figure_data(b.figure, format, html));
      if (b.kind == Block::Kind::kTable) bd.set("table", table_data(b.table, format));
      blocks.push_back(bd);
    }
    data sd = entry;
    sd.set("blocks", blocks);
    sections.push_back(sd);
  }
  d.set("toc", toc);
  d.set("sections", sections);
  return d;
}

}  // namespace

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    switch (ch) {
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
      case '\t':
      case '\n':
      case '\r':
        out += ch;  // whitespace in HTML text and attribute values
        break;
      default:
        if (const std::size_t n = plot::control_character_length(text, i); n > 0) {
          out += plot::kReplacementCharacter;
          i += n - 1;
        } else {
          out += ch;
        }
    }
  }
  return out;
}

std::string render_html(const Document& document, const HtmlFigures& figures) {
  return render_template("report.html", document_data(document, Format::kHtml, &figures),
                         Format::kHtml);
}

std::string render_markdown(const Document& document) {
  const std::string md = render_template(
      "report.md", document_data(document, Format::kMarkdown, nullptr), Format::kMarkdown);
  // Mustache sections leave blank lines where they render nothing; one blank line between blocks
  // is all Markdown needs (whitespace only: no text is added or removed).
  std::string tidy;
  tidy.reserve(md.size());
  std::size_t newlines = 0;
  for (char c : md) {
    newlines = c == '\n' ? newlines + 1 : 0;
    if (newlines <= 2) tidy += c;
  }
  return tidy;
}

std::string render_prose(std::string_view name, const data& d) {
  return render_template(name, d, Format::kMarkdown);
}

}  // namespace rotor::report
