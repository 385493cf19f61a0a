// A value stored into its key's member, and `--set section.key=value` (assign.hpp).
#include "assign.hpp"

#include <limits>
#include <type_traits>

#include "syntax_error.hpp"
#include "toml_reader.hpp"
#include "validate.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

template <class T>
void store_integer(T* p, const KeyDef& d, const Value& v, const std::string& raw, const std::string& where) {
  const std::string head = full_name(d) + " = " + raw;
  if (v.kind != Value::Kind::integer) fail(where, wrong_type_message(d, v, raw));
  check_range(d, static_cast<double>(v.i), head, where);
  // The table's bounds keep values inside T; this guards a row whose bounds forgot to.
  if constexpr (std::is_unsigned_v<T>) {
    if (v.i < 0) fail(where, head + " is out of range: " + must_be(d));
  } else {
    if (v.i < std::numeric_limits<T>::min() || v.i > std::numeric_limits<T>::max())
      fail(where, head + " is out of range: " + must_be(d));
  }
  *p = static_cast<T>(v.i);
}

}  // namespace

std::string wrong_type_message(const KeyDef& d, const Value& v, const std::string& raw) {
  std::string why = " (got " + std::string(kind_words(v.kind)) + ")";
  const Type t = type_of(d);
  if (v.kind == Value::Kind::word && (t == Type::string || t == Type::choice))
    why = " (strings are written in quotes: " + toml_string(v.s) + ")";
  return full_name(d) + " = " + raw + ": " + must_be(d) + why;
}

void assign(const KeyDef& d, SimConfig& c, const Value& v, const std::string& raw, const std::string& where) {
  const std::string head = full_name(d) + " = " + raw;
  const bool is_text = v.kind == Value::Kind::string;
  const auto wrong_type = [&]() { fail(where, wrong_type_message(d, v, raw)); };
  std::visit(Overloaded{[&](int* p) { store_integer(p, d, v, raw, where); },
                        [&](long* p) { store_integer(p, d, v, raw, where); },
                        [&](std::uint64_t* p) { store_integer(p, d, v, raw, where); },
                        [&](double* p) {
                          // Integers are fine for a float key (Lx = 168).
                          if (v.kind == Value::Kind::integer) {
                            *p = static_cast<double>(v.i);
                          } else if (v.kind == Value::Kind::real) {
                            *p = v.d;
                          } else {
                            wrong_type();
                          }
                          check_range(d, *p, head, where);
                        },
                        [&](bool* p) {
                          if (v.kind != Value::Kind::boolean) wrong_type();
                          *p = v.b;
                        },
                        [&](std::string* p) {
                          if (!is_text) wrong_type();
                          if (v.s.empty()) fail(where, head + ": " + must_be(d));
                          *p = v.s;
                        },
                        [&](const ChoiceRef& r) {
                          if (!is_text) wrong_type();
                          for (const Choice& ch : *r.choices) {
                            if (v.s == ch.name) {
                              r.set(r.target, ch.value);
                              return;
                            }
                          }
                          fail(where, head + ": " + must_be(d));
                        }},
             d.field(c));
}

// ---- --set section.key=value ----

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

std::optional<std::string_view> override_name(std::string_view override_text) {
  const auto eq = override_text.find('=');
  if (eq == std::string_view::npos) return std::nullopt;
  return trim(override_text.substr(0, eq));
}

void apply_override(const std::string& override_text, SimConfig& c, Settings& settings) {
  // A value may hold a newline ("--set 'output.dir="""a<newline>b"""'"); messages stay one line.
  const std::string where = "--set " + one_line(override_text, 200);
  const auto eq = override_text.find('=');
  const std::optional<std::string_view> written = override_name(override_text);
  const std::string_view name = written.value_or(std::string_view());
  const auto dot = name.find('.');
  if (!written || dot == std::string_view::npos || dot == 0 || dot + 1 == name.size() ||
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
