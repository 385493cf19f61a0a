#pragma once
// A value meets its key: the value as the reader found it (Value), stored into its key's member
// after the checks that need only that key: the TOML type (an integer for a float key is fine, a
// float for an integer key is not) and the numeric range. And `--set section.key=value`, one key
// changed after the file is read.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "key_table.hpp"

namespace granhydro::config {

// A value as the reader found it, before it meets its key: what toml++ parsed (or a bare word
// of `--set`), without toml++'s types, so that assignment and validation need no TOML library.
struct Value {
  // `word` is an unquoted word that is no TOML value (free_slip without quotes); `--set` takes it
  // as a string, a file refuses it. The last kinds are legal TOML that no key takes.
  enum class Kind { integer, real, boolean, string, word, array, table, date_time };
  Kind kind = Kind::word;
  std::int64_t i = 0;
  double d = 0.0;
  bool b = false;
  std::string s;
};

// "an integer", "a float", ... for "(got a float)".
inline const char* kind_words(Value::Kind k) {
  switch (k) {
    case Value::Kind::integer: return "an integer";
    case Value::Kind::real: return "a float";
    case Value::Kind::boolean: return "a boolean";
    case Value::Kind::string: return "a string";
    case Value::Kind::word: return "a bare word";
    case Value::Kind::array: return "an array";
    case Value::Kind::table: return "a table";
    case Value::Kind::date_time: return "a date or time";
  }
  return "";
}

// `raw` is the value as written, for the message ("grid.nx = -3 is out of range: ..."); `where`
// places the message.
void assign(const KeyDef& d, SimConfig& c, const Value& v, const std::string& raw, const std::string& where);

// The message for a value of the wrong kind: "grid.nx = 64.0: must be an integer in [1, 100000]
// (got a float)", with a hint for a string written without quotes.
std::string wrong_type_message(const KeyDef& d, const Value& v, const std::string& raw);

// ---- --set ----
// The value is TOML, except that a string may be a bare word (--set walls.slip=free_slip), since
// shells make quotes awkward.

// Applies one override to c and records it in `settings`; errors are placed at "--set TEXT".
void apply_override(const std::string& override_text, SimConfig& c, Settings& settings);

// The name an override sets, as written before its '=' without the spaces around it ("grid.nx"),
// whether or not it is a key; nothing when there is no '='.
std::optional<std::string_view> override_name(std::string_view override_text);

}  // namespace granhydro::config
