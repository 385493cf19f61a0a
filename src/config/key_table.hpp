#pragma once
// The key table: one row per SimConfig member (section, key, allowed range, units, meaning, and
// the member itself). The reader, `--set`, validate(), to_toml and docs/config.md all walk this
// table, so a new member needs one row in key_table.cpp and nothing else here.
// The default of every key is SimConfig{}'s member: the table holds no defaults of its own.
// Below the table: where a key got its value, and errors placed there. A place is "run.toml:12:6"
// (file, line, column) or "--set grid.nx=64"; every message starts with it, so that it names the
// line to fix.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "granhydro/config/config_error.hpp"
#include "granhydro/config/run_config.hpp"

namespace granhydro::config {

// An enum member seen through its integer value, so that one code path serves every choice key.
struct Choice {
  const char* name;
  int value;
};
using Choices = std::vector<Choice>;

struct ChoiceRef {
  void* target;
  const Choices* choices;  // in the order shown in messages and docs
  int (*get)(const void*);
  void (*set)(void*, int);
};

// The SimConfig member behind a key. The alternative held fixes the key's TOML type.
using FieldRef = std::variant<int*, long*, std::uint64_t*, double*, bool*, std::string*, ChoiceRef>;
using FieldFn = FieldRef (*)(SimConfig&);

// One end of an allowed interval: none, open (strict) or closed, at a number or at another key's
// value (`other`, a full key name). Bounds on other keys can only be checked once the whole
// config is known, so validate() checks them, not the reader.
struct Bound {
  enum Kind { none, open, closed };
  Kind kind = none;
  double value = 0.0;
  const char* other = nullptr;
};
constexpr Bound any() { return {}; }
constexpr Bound gt(double v) { return {Bound::open, v, nullptr}; }
constexpr Bound ge(double v) { return {Bound::closed, v, nullptr}; }
constexpr Bound lt(double v) { return {Bound::open, v, nullptr}; }
constexpr Bound le(double v) { return {Bound::closed, v, nullptr}; }
constexpr Bound gt_key(const char* k) { return {Bound::open, 0.0, k}; }
constexpr Bound lt_key(const char* k) { return {Bound::open, 0.0, k}; }

struct KeyDef {
  const char* section;
  const char* key;
  Bound lo, hi;         // numbers only; string keys must be non-empty, choices one of the names
  const char* units;    // "-" for dimensionless
  const char* meaning;  // one line for docs/config.md
  FieldFn field;        // the member: SimConfig::<section>.<key>
};

struct SectionDef {
  const char* name;
  const char* meaning;
};

// The TOML type a key takes (a choice is a string from a fixed list).
enum class Type { integer, real, boolean, string, choice };

const std::vector<SectionDef>& sections();
const std::vector<KeyDef>& key_table();

// Lookups; nullptr when there is no such section or key (names are case-sensitive).
const SectionDef* find_section(std::string_view name);
const KeyDef* find_key(std::string_view section, std::string_view key);
const KeyDef* find_key(std::string_view full_name);  // "grid.nx"

std::string full_name(const KeyDef& d);  // "grid.nx"
Type type_of(const KeyDef& d);
const Choices* choices_of(const KeyDef& d);  // nullptr unless a choice key
// The member of a const config; callers only read through the result.
FieldRef field_of(const KeyDef& d, const SimConfig& c);
double number_of(const KeyDef& d, const SimConfig& c);  // numeric members only; else 0

std::vector<std::string> section_names();
std::vector<std::string> keys_of(std::string_view section);

// std::visit with one lambda per alternative.
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

// ---- where a key got its value ----

struct SetAt {
  std::string where;  // "run.toml:12:6" or "--set grid.nx=64"
  std::string raw;    // the value as written there
  int order = 0;      // which setting came later: the file in reading order, then each --set
};
using SetMap = std::map<const KeyDef*, SetAt>;

// The settings of one parse, in the order they happened.
struct Settings {
  SetMap at;
  int last = 0;
  void record(const KeyDef& d, const std::string& where, const std::string& raw) { at[&d] = SetAt{where, raw, ++last}; }
};

// "where: message", or the message alone when there is no place (a config built in code).
[[noreturn]] inline void fail(const std::string& where, const std::string& message) {
  throw ConfigError(where.empty() ? message : where + ": " + message);
}

}  // namespace granhydro::config
