// `--set section.key=value` (overrides.hpp).
#include "overrides.hpp"

#include <string_view>

#include "assign.hpp"
#include "key_table.hpp"
#include "suggest.hpp"
#include "syntax_error.hpp"
#include "toml_reader.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// What the text after '=' says for key d: a string or choice key takes any text that does not
// start with a quote as written; a bare word elsewhere is kept as one, for the type message.
Value read_value(const KeyDef& d, std::string_view text, const std::string& shown, const std::string& where) {
  const Type t = type_of(d);
  const bool quoted = !text.empty() && (text[0] == '"' || text[0] == '\'');
  Value v;
  if ((t == Type::string || t == Type::choice) && !quoted) {
    v.kind = Value::Kind::string;
    v.s = std::string(text);
    return v;
  }
  if (text.empty()) fail(where, full_name(d) + ": missing value after '='");
  if (is_bare_word(text)) {
    v.s = std::string(text);
    return v;  // Value::Kind::word
  }
  const ParsedValue parsed = parse_toml_value(text);
  if (!parsed.error.empty()) fail(where, full_name(d) + " = " + shown + ": invalid TOML: " + parsed.error);
  return parsed.value;
}

}  // namespace

void apply_override(const std::string& override_text, SimConfig& c, Settings& settings) {
  // A value may hold a newline ("--set 'output.dir="""a<newline>b"""'"); messages stay one line.
  const std::string where = "--set " + one_line(override_text, 200);
  const auto eq = override_text.find('=');
  const std::string_view name =
      trim(std::string_view(override_text).substr(0, eq == std::string::npos ? override_text.size() : eq));
  const auto dot = name.find('.');
  if (eq == std::string::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == name.size() ||
      name.find('.', dot + 1) != std::string_view::npos)
    fail(where, "expected section.key=value, e.g. --set grid.nx=64");
  const std::string_view section = name.substr(0, dot);
  const std::string_view key = name.substr(dot + 1);
  if (!find_section(section)) fail(where, unknown_section_message(section));
  const KeyDef* d = find_key(section, key);
  if (!d) fail(where, unknown_key_message(section, key));

  const std::string text(trim(std::string_view(override_text).substr(eq + 1)));
  const std::string shown = one_line(text, 200);
  assign(*d, c, read_value(*d, text, shown, where), shown, where);
  settings.record(*d, where, shown);
}

}  // namespace granhydro::config
