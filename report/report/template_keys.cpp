#include "report/template_keys.hpp"

#include <algorithm>

namespace rotor::report {
namespace {

using kainjow::mustache::data;

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

// Looks `key` up from the innermost context outward, as mustache does ("." is the context).
const data* resolve(const std::vector<const data*>& stack, const std::string& key) {
  for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
    if (key == ".") return *it;
    if (const data* d = (*it)->get(key)) return d;
  }
  return nullptr;
}

bool is_truthy(const data* d) {
  return d && !d->is_false() && !d->is_empty_list() && !d->is_invalid() &&
         !(d->is_string() && d->string_value().empty());
}

class Walker {
 public:
  Walker(const std::vector<std::pair<std::string, std::string>>& partials) : partials_(partials) {}

  // Walks tags[begin, end) (a balanced run) in `stack`; `active` is false inside a section that
  // renders nothing.
  void walk(const std::vector<TemplateTag>& tags,
            std::size_t begin,
            std::size_t end,
            std::vector<const data*>& stack,
            bool active,
            int depth) {
    for (std::size_t i = begin; i < end; ++i) {
      const TemplateTag& t = tags[i];
      if (t.kind == '!') continue;
      if (t.kind == '/') {
        report('/', t.key);  // an end without its section
        continue;
      }
      if (t.kind == '#' || t.kind == '^') {
        const std::size_t close = matching_end(tags, i, end);
        if (close == end) {
          report('/', t.key);
          return;
        }
        const data* value = active ? resolve(stack, t.key) : nullptr;
        if (active && !value) report(t.kind, t.key);
        if (!active) {
          walk(tags, i + 1, close, stack, false, depth);
        } else if (t.kind == '^') {
          walk(tags, i + 1, close, stack, !is_truthy(value), depth);
        } else if (value && value->is_non_empty_list()) {
          for (const data& item : value->list_value()) {
            stack.push_back(&item);
            walk(tags, i + 1, close, stack, true, depth);
            stack.pop_back();
          }
        } else if (value && value->is_object()) {
          stack.push_back(value);
          walk(tags, i + 1, close, stack, true, depth);
          stack.pop_back();
        } else {
          walk(tags, i + 1, close, stack, is_truthy(value), depth);
        }
        i = close;
        continue;
      }
      if (!active) continue;
      if (t.kind == '>') {
        const auto it = std::find_if(partials_.begin(), partials_.end(),
                                     [&](const auto& p) { return p.first == t.key; });
        if (it == partials_.end()) {
          report('>', t.key);
        } else if (depth < 16) {  // partials may recurse; the templates nest two deep
          const std::vector<TemplateTag> inner = template_tags(it->second);
          walk(inner, 0, inner.size(), stack, true, depth + 1);
        }
        continue;
      }
      if (!resolve(stack, t.key)) report(t.kind, t.key);
    }
  }

  std::vector<std::string> unresolved;

 private:
  static std::size_t matching_end(const std::vector<TemplateTag>& tags,
                                  std::size_t open,
                                  std::size_t end) {
    int level = 0;
    for (std::size_t j = open + 1; j < end; ++j) {
      if ((tags[j].kind == '#' || tags[j].kind == '^') && tags[j].key == tags[open].key) ++level;
      if (tags[j].kind == '/' && tags[j].key == tags[open].key) {
        if (level == 0) return j;
        --level;
      }
    }
    return end;
  }

  void report(char kind, const std::string& key) {
    std::string entry = std::string(1, kind == '{' || kind == '&' ? ' ' : kind) + key;
    if (std::find(unresolved.begin(), unresolved.end(), entry) == unresolved.end())
      unresolved.push_back(std::move(entry));
  }

  const std::vector<std::pair<std::string, std::string>>& partials_;
};

}  // namespace

std::vector<TemplateTag> template_tags(std::string_view text) {
  std::vector<TemplateTag> tags;
  std::size_t pos = 0;
  while ((pos = text.find("{{", pos)) != std::string_view::npos) {
    const bool triple = text.substr(pos, 3) == "{{{";
    const std::string_view close = triple ? "}}}" : "}}";
    const std::size_t body = pos + (triple ? 3 : 2);
    const std::size_t stop = text.find(close, body);
    if (stop == std::string_view::npos) break;
    std::string inner = trimmed(text.substr(body, stop - body));
    TemplateTag tag;
    if (triple) {
      tag.kind = '{';
    } else if (!inner.empty() &&
               std::string_view("#^/>!&").find(inner[0]) != std::string_view::npos) {
      tag.kind = inner[0];
      inner = trimmed(std::string_view(inner).substr(1));
    }
    tag.key = std::move(inner);
    tags.push_back(std::move(tag));
    pos = stop + close.size();
  }
  return tags;
}

bool is_plain_key(std::string_view key) {
  if (key.empty()) return false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    const bool letter = (c >= 'a' && c <= 'z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

std::vector<std::string> unresolved_template_keys(
    std::string_view text,
    const data& d,
    const std::vector<std::pair<std::string, std::string>>& partials) {
  const std::vector<TemplateTag> tags = template_tags(text);
  Walker walker(partials);
  std::vector<const data*> stack{&d};
  walker.walk(tags, 0, tags.size(), stack, true, 0);
  return walker.unresolved;
}

}  // namespace rotor::report
