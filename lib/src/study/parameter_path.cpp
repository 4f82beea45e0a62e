#include "rotor/study/parameter_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "rotor/study/apply_parameter.hpp"

namespace rotor::study {
namespace {

bool is_key_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
         ch == '_' || ch == '-';
}

}  // namespace

ParameterPath parse_parameter_path(const std::string& text, const SourceLocation& where) {
  ParameterPath path{text, {}};
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) {
    report_input_error(where, fmt::format("parameter path '{}': {}", text, why));
  };
  while (true) {
    PathPart part;
    if (i < text.size() && text[i] == '"') {  // a quoted part: a name with spaces
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string::npos) fail("a quoted part has no closing '\"'");
      part.key = text.substr(i + 1, close - i - 1);
      i = close + 1;
      if (part.key.empty()) fail("an empty quoted part");
    } else
      while (i < text.size() && is_key_char(text[i])) part.key += text[i++];
    if (part.key.empty())
      fail("expected a key (letters, digits, '_', '-') at character " + std::to_string(i + 1));
    if (i < text.size() && text[i] == '[') {
      ++i;
      std::size_t index = 0;
      std::size_t digits = 0;
      while (i < text.size() && text[i] >= '0' && text[i] <= '9' && digits < 9) {
        index = index * 10 + static_cast<std::size_t>(text[i++] - '0');
        ++digits;
      }
      if (digits == 0 || i >= text.size() || text[i] != ']')
        fail("expected an index and ']' after '['");
      if (index == 0) fail("indices count from 1");
      ++i;
      part.index = index;
    }
    path.parts.push_back(std::move(part));
    if (i == text.size()) break;
    if (text[i] != '.') fail(fmt::format("unexpected '{}' at character {}", text[i], i + 1));
    ++i;
  }
  return path;
}

void apply_parameter(toml::table& root,
                     const ParameterPath& path,
                     double value,
                     const SourceLocation& where) {
  const auto fail = [&](const std::string& why) {
    report_input_error(where, fmt::format("parameter path '{}': {}", path.text, why));
  };
  toml::table* table = &root;
  std::string walked;
  for (std::size_t p = 0; p < path.parts.size(); ++p) {
    const PathPart& part = path.parts[p];
    const bool last = p + 1 == path.parts.size();
    const std::string here = walked.empty() ? part.key : walked + "." + part.key;
    toml::node* node = table->get(part.key);
    if (last && !part.index) {
      if (node && !(node->is_number())) fail(fmt::format("'{}' is not a number in the case", here));
      const bool integral = std::nearbyint(value) == value && std::abs(value) < 9e15;
      if (node && node->is_integer() && integral)
        table->insert_or_assign(part.key, static_cast<std::int64_t>(value));
      else
        table->insert_or_assign(part.key, value);
      return;
    }
    if (!node) fail(fmt::format("the case has no '{}'", here));
    if (toml::array* array = node->as_array()) {
      std::size_t index = 0;
      if (part.index) {
        index = *part.index;
        if (index > array->size())
          fail(fmt::format("the case has {} '{}' tables, not {}", array->size(), part.key, index));
        walked = fmt::format("{}[{}]", here, index);
      } else {  // the next part names one of the tables
        if (last) fail(fmt::format("'{}' is an array: give an index or a name", here));
        const std::string& name = path.parts[++p].key;
        for (std::size_t k = 0; k < array->size(); ++k) {
          const toml::table* t = array->get(k)->as_table();
          if (t && t->get("name") && t->get("name")->value<std::string>() == name) index = k + 1;
        }
        if (index == 0) fail(fmt::format("no '{}' table is named '{}'", part.key, name));
        if (path.parts[p].index) fail("a name takes no index");
        walked = fmt::format("{}[{}]", here, index);
        if (p + 1 == path.parts.size()) fail("the path ends at a table, not at a key");
      }
      table = array->get(index - 1)->as_table();
      if (!table) fail(fmt::format("'{}' is not a table", walked));
      if (last) fail("the path ends at a table, not at a key");
      continue;
    }
    if (part.index) fail(fmt::format("'{}' is not an array of tables", here));
    table = node->as_table();
    if (!table) fail(fmt::format("'{}' is not a table", here));
    if (last) fail("the path ends at a table, not at a key");
    walked = here;
  }
}

}  // namespace rotor::study
