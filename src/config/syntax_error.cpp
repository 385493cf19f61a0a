// Messages for text that is not TOML (syntax_error.hpp).
#include "syntax_error.hpp"

#include "assign.hpp"
#include "key_table.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

bool is_space(char ch) { return ch == ' ' || ch == '\t'; }
bool is_bare_key_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// A line of the form `key = value` (a bare or dotted key): the key without spaces, and the value
// as written up to a comment. A quoted value is kept whole, since a '#' in it is no comment.
struct KeyValueLine {
  std::string key;
  std::string value;
  std::size_t value_at = 0;  // byte offset of the value in the line
};

bool read_key_value_line(std::string_view line, KeyValueLine& out) {
  std::size_t p = 0;
  std::string key;
  while (true) {
    while (p < line.size() && is_space(line[p])) ++p;
    const std::size_t start = p;
    while (p < line.size() && is_bare_key_char(line[p])) ++p;
    if (p == start) return false;
    key += line.substr(start, p - start);
    while (p < line.size() && is_space(line[p])) ++p;
    if (p < line.size() && line[p] == '.') {
      key += '.';
      ++p;
      continue;
    }
    break;
  }
  if (p >= line.size() || line[p] != '=') return false;
  std::size_t at = p + 1;
  while (at < line.size() && is_space(line[at])) ++at;
  std::string_view value = trim(line.substr(at));
  out.value_at = at;
  if (!value.empty() && value[0] != '"' && value[0] != '\'') value = trim(value.substr(0, value.find('#')));
  out.key = key;
  out.value = std::string(value);
  return true;
}

// The table that a line belongs to: the name in the last [header] or [[header]] above it, or ""
// at the top of the file.
std::string section_above(const SourceText& text, int line) {
  for (int n = line - 1; n >= 1; --n) {
    std::string_view s = trim(text.line(n));
    if (s.empty() || s[0] != '[') continue;
    const bool array = s.substr(0, 2) == "[[";
    s.remove_prefix(array ? 2 : 1);
    std::string name;
    for (const char ch : s.substr(0, s.find(']')))
      if (!is_space(ch)) name += ch;
    return name;
  }
  return "";
}

std::size_t code_points(std::string_view s) {
  std::size_t n = 0;
  for (const char ch : s) n += (static_cast<unsigned char>(ch) & 0xC0u) != 0x80u;
  return n;
}

}  // namespace

std::string toml_reason(std::string_view description) {
  constexpr std::string_view lead = "Error while parsing ";
  const std::size_t colon = description.find(": ");
  if (description.substr(0, lead.size()) != lead || colon == std::string_view::npos || colon == lead.size())
    return one_line(description, 200);
  // toml++'s scopes: "decimal integer", "floating-point", "string", "array", "table header", ...
  std::string what(description.substr(lead.size(), colon - lead.size()));
  if (what.size() >= 14 && what.compare(what.size() - 14, 14, "floating-point") == 0) what += " number";
  const char* article = std::string_view("aeioAEIO").find(what[0]) != std::string_view::npos ? "an " : "a ";
  // toml++ may quote the character it saw raw, a newline included; messages stay one line.
  return one_line(description.substr(colon + 2), 200) + " (while parsing " + article + what + ")";
}

bool is_bare_word(std::string_view text) {
  if (text.empty() || !((text[0] >= 'a' && text[0] <= 'z') || (text[0] >= 'A' && text[0] <= 'Z') || text[0] == '_'))
    return false;
  for (const char ch : text)
    if (!is_bare_key_char(ch)) return false;
  return text != "true" && text != "false" && text != "inf" && text != "nan";
}

std::string syntax_error_message(const SourceText& text, const std::string& name, int line, int column,
                                 std::string_view description) {
  const std::string where =
      line > 0 ? name + ":" + std::to_string(line) + (column > 0 ? ":" + std::to_string(column) : "") : name;
  const std::string_view line_text = text.line(line);
  // toml++ meets the line's end inside a string and calls the newline a forbidden control
  // character; the person forgot the closing quote.
  std::string reason = toml_reason(description);
  if (description.substr(0, 27) == "Error while parsing string:" && column > 0 &&
      std::size_t(column) > code_points(line_text))
    reason = "unterminated string (no closing quote on its line)";
  KeyValueLine kv;
  if (!read_key_value_line(line_text, kv)) {
    std::string reads;
    if (!trim(line_text).empty()) reads = "; the line reads '" + one_line(trim(line_text), 60) + "'";
    return where + ": invalid TOML: " + reason + reads;
  }
  const std::string section = section_above(text, line);
  const std::string key = section.empty() ? kv.key : section + "." + kv.key;
  const KeyDef* d = find_key(key);
  if (d && key == full_name(*d) && is_bare_word(kv.value)) {
    // Placed at the word, as every message about a value is.
    Value word;
    word.s = kv.value;
    const std::size_t value_column = code_points(line_text.substr(0, kv.value_at)) + 1;
    return name + ":" + std::to_string(line) + ":" + std::to_string(value_column) + ": " +
           wrong_type_message(*d, word, kv.value);
  }
  const std::string head = kv.value.empty() ? key : key + " = " + one_line(kv.value, 60);
  return where + ": " + head + ": invalid TOML: " + reason;
}

}  // namespace granhydro::config
