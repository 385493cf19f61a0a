#pragma once
// The text of a config file as toml++ counts it: lines from 1, columns in code points from 1
// (after a UTF-8 byte order mark). Turns toml++'s source positions back into the text written
// there, for messages that quote the value as written ("grid.nx = 064").
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace granhydro::config {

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
