#include "report/markdown.hpp"

#include <cmark-gfm.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "rotor/plot/control_characters.hpp"

namespace rotor::report {
namespace {

using plot::control_character_length;
using plot::kReplacementCharacter;

// Line structure that Markdown prose keeps; every other control character is replaced.
constexpr std::string_view kProseWhitespace = "\t\n\r";

struct NodeFree {
  void operator()(cmark_node* node) const { cmark_node_free(node); }
};
using Document = std::unique_ptr<cmark_node, NodeFree>;

std::string take(char* text) {
  std::string out(text);
  std::free(text);
  return out;
}

// cmark's _scan_dangerous_url (safe mode), on the URL as a browser reads it: leading spaces and
// controls dropped, tabs and line breaks removed anywhere (the WHATWG URL parser ignores them,
// so "java\tscript:" is "javascript:").
bool unsafe_url(const char* url) {
  std::string s;
  for (const char* p = url; p != nullptr && *p != '\0'; ++p) {
    const auto c = static_cast<unsigned char>(*p);
    if ((s.empty() && c <= 0x20) || c == '\t' || c == '\n' || c == '\r') continue;
    s += static_cast<char>(std::tolower(c));
    if (s.size() >= 16) break;  // the longest prefix tested is "data:image/jpeg"
  }
  for (std::string_view image :
       {"data:image/png", "data:image/gif", "data:image/jpeg", "data:image/webp"}) {
    if (s.starts_with(image)) return false;
  }
  for (std::string_view scheme : {"javascript:", "vbscript:", "file:", "data:"}) {
    if (s.starts_with(scheme)) return true;
  }
  return false;
}

// Removes raw HTML and unsafe URLs from `doc`; true when anything was removed.
bool strip_unsafe(cmark_node* doc) {
  std::vector<cmark_node*> html;
  bool changed = false;
  cmark_iter* it = cmark_iter_new(doc);
  for (cmark_event_type ev; (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE;) {
    if (ev != CMARK_EVENT_ENTER) continue;
    cmark_node* node = cmark_iter_get_node(it);
    const cmark_node_type type = cmark_node_get_type(node);
    if (type == CMARK_NODE_HTML_BLOCK || type == CMARK_NODE_HTML_INLINE) {
      html.push_back(node);
    } else if ((type == CMARK_NODE_LINK || type == CMARK_NODE_IMAGE) &&
               unsafe_url(cmark_node_get_url(node))) {
      cmark_node_set_url(node, "");
      changed = true;
    }
  }
  cmark_iter_free(it);
  // HTML nodes are leaves: freeing them after the walk leaves the rest of the tree intact.
  for (cmark_node* node : html) cmark_node_free(node);
  return changed || !html.empty();
}

// The cleaned prose and its parsed document.
struct Sanitized {
  std::string markdown;
  Document doc;
};

Sanitized sanitize(std::string_view markdown) {
  std::string text = plot::replace_control_characters(markdown, kProseWhitespace);
  Document doc(cmark_parse_document(text.data(), text.size(), CMARK_OPT_DEFAULT));
  if (strip_unsafe(doc.get()))
    text = take(cmark_render_commonmark(doc.get(), CMARK_OPT_DEFAULT, 0));
  return {std::move(text), std::move(doc)};
}

}  // namespace

std::string escape_markdown(std::string_view text) {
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
      case '\\':
      case '`':
      case '*':
      case '_':
      case '[':
      case ']':
      case '|':
      case '~':
      case '#':
        out += '\\';
        out += ch;
        break;
      case '\n':
      case '\r':
      case '\t':
        out += ' ';
        break;
      default:
        if (const std::size_t n = control_character_length(text, i); n > 0) {
          out += kReplacementCharacter;
          i += n - 1;
        } else {
          out += ch;
        }
    }
  }
  return out;
}

std::string markdown_code_span(std::string_view text) {
  if (text.empty()) return {};
  std::string content = plot::replace_control_characters(text, kProseWhitespace);
  std::replace_if(
      content.begin(), content.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; },
      ' ');
  std::size_t longest = 0;
  for (std::size_t run = 0; char c : content) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  const std::string fence(longest + 1, '`');
  const bool all_spaces = content.find_first_not_of(' ') == std::string::npos;
  const auto needs_pad = [](char c) { return c == '`' || c == ' '; };
  const bool pad = !all_spaces && (needs_pad(content.front()) || needs_pad(content.back()));
  const std::string space = pad ? " " : "";
  return fence + space + content + space + fence;
}

std::string sanitize_markdown(std::string_view markdown) {
  return std::move(sanitize(markdown).markdown);
}

std::string markdown_to_html(std::string_view markdown) {
  const Sanitized s = sanitize(markdown);
  // CMARK_OPT_DEFAULT is cmark's safe mode too: raw HTML becomes a comment, javascript: links
  // empty (nothing of either is left to it).
  return take(cmark_render_html(s.doc.get(), CMARK_OPT_DEFAULT, nullptr));
}

std::string markdown_inline_html(std::string_view markdown) {
  std::string html = markdown_to_html(markdown);
  while (!html.empty() && html.back() == '\n') html.pop_back();
  if (html.starts_with("<p>") && html.ends_with("</p>") && html.find("<p>", 3) == std::string::npos)
    html = html.substr(3, html.size() - 7);
  return html;
}

}  // namespace rotor::report
