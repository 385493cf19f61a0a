#pragma once
// A value as the reader found it, before it meets its key: what toml++ parsed (or a bare word
// of `--set`), without toml++'s types, so that assignment and validation need no TOML library.
#include <cstdint>
#include <string>

namespace granhydro::config {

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

}  // namespace granhydro::config
