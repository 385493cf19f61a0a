#pragma once
// The TOML reader: toml++ parses the text (all of TOML 1.0), then every table and value is held
// against the key table. granhydro's strictness sits on top: only [section] tables of known
// sections, only their known keys, scalar values of the key's type and range.
// The only file that includes toml++; nothing of it shows in this header.
#include <string>
#include <string_view>

#include "value.hpp"
#include "where.hpp"

namespace granhydro::config {

// Reads a config file's text (`name` places messages: "name:line:column") into c, and records in
// `settings` where each key was set. Throws ConfigError at the first problem in reading order.
void read_toml(const std::string& text, const std::string& name, SimConfig& c, Settings& settings);

// One TOML value as `--set` writes it ("64", "1e-3", "true", "'a path'"). On failure `error` is
// the reason, without a place.
struct ParsedValue {
  Value value;
  std::string error;
};
ParsedValue parse_toml_value(std::string_view text);

}  // namespace granhydro::config
