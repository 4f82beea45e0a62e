#pragma once
// The keys a mustache template uses, checked against the data it is rendered with. A tag whose
// key resolves nowhere renders as nothing (a variable) or as false (a section) without any
// error, so a misspelt key, or a tag with stray characters such as ``{{#`has_operating`}}``,
// silently picks the wrong branch; render.cpp refuses to render such a template.
#include <kainjow/mustache.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace rotor::report {

// One tag of a template: `kind` is '#' (section), '^' (inverted section), '/' (section end),
// '>' (partial), '!' (comment), '&' or '{' (unescaped variable), ' ' (escaped variable).
struct TemplateTag {
  char kind = ' ';
  std::string key;  // trimmed of spaces
};

// Every tag of `text`, in order. Assumes the default delimiters {{ }} (no template changes them).
std::vector<TemplateTag> template_tags(std::string_view text);

// True when `key` is a plain key: [a-z_][a-z0-9_]*.
bool is_plain_key(std::string_view key);

// The keys of `text` (with its partials, `partials` maps a partial's key such as "figure_md" to
// its text) that are used while rendering with `data` and resolve in no context: walked as
// mustache renders, so a section that renders nothing (false, an empty list, an inverted section
// of a true value) has its inner keys unchecked, and a list's body is checked in every item's
// context. Each key is listed once, in order of first use, with the kind of its tag in front
// ("#has_operating", " name"). Unbalanced sections are listed as "/key".
std::vector<std::string> unresolved_template_keys(
    std::string_view text,
    const kainjow::mustache::data& data,
    const std::vector<std::pair<std::string, std::string>>& partials);

}  // namespace rotor::report
