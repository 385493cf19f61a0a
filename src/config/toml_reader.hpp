#pragma once
// The TOML reader: toml++ parses the text (all of TOML 1.0), then every table and value is held
// against the key table. granhydro's strictness sits on top: only [section] tables of known
// sections, only their known keys, scalar values of the key's type and range.
// The only file that includes toml++; nothing of it shows in this header.
// With it, the text of a config file as toml++ counts it (SourceText): lines from 1, columns in
// code points from 1 (after a UTF-8 byte order mark), so that toml++'s source positions turn back
// into the text written there, for messages that quote the value as written ("grid.nx = 064").
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "assign.hpp"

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

// ---- the text, line by line and column by column ----

class SourceText {
 public:
  explicit SourceText(std::string_view text);  // the text must outlive this object

  int lines() const { return static_cast<int>(starts_.size()); }
  // Line `n` (from 1) without its line ending; "" past the end.
  std::string_view line(int n) const;
  // The text from (line, column) up to, not including, (end_line, end_column); "" when either
  // position is not in the text.
  std::string_view between(int line, int column, int end_line, int end_column) const;

 private:
  std::size_t offset(int line, int column) const;  // npos when outside the text

  std::string_view text_;
  std::vector<std::size_t> starts_;  // byte offset of each line's first character
};

// TOML files are UTF-8 text without control characters other than tab (comments included).
// toml++ refuses the same bytes, but says "invalid utf-8 sequence" at a column past the byte;
// this names the byte, its line and column, and asks whether the file is binary.
void check_utf8_text(const SourceText& text, const std::string& name);

}  // namespace granhydro::config
