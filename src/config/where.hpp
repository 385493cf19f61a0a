#pragma once
// Where a key got its value, and errors placed there. A place is "run.toml:12:6" (file, line,
// column) or "--set grid.nx=64"; every message starts with it, so that it names the line to fix.
#include <map>
#include <string>

#include "granhydro/config/config_error.hpp"
#include "key_table.hpp"

namespace granhydro::config {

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
