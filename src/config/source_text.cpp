// The text of a config file, line by line and column by column (source_text.hpp).
#include "source_text.hpp"

#include <cstdio>

#include "where.hpp"

namespace granhydro::config {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// The length of the valid UTF-8 sequence at s[p], or 0 when it is not one (overlong forms and
// surrogates included).
std::size_t utf8_length(std::string_view s, std::size_t p) {
  const auto b = [&](std::size_t i) { return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u; };
  const unsigned c = b(p);
  const auto cont = [&](std::size_t i) { return (b(i) & 0xC0u) == 0x80u; };
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(p + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
    return b(p + 1) >= lo && b(p + 1) <= hi && cont(p + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
    return b(p + 1) >= lo && b(p + 1) <= hi && cont(p + 2) && cont(p + 3) ? 4 : 0;
  }
  return 0;
}

// A line as readable ASCII: printable characters as they are, every other byte as \xNN (the
// line may be anything but text); at most `limit` bytes.
std::string escaped(std::string_view line, std::size_t limit = 60) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (std::size_t p = 0; p < line.size() && p < limit; ++p) {
    const auto u = static_cast<unsigned char>(line[p]);
    if (u >= 0x20 && u < 0x7f) {
      out += line[p];
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return line.size() > limit ? out + "..." : out;
}

// A line without its '\n' and, for CRLF files, the '\r' before it.
std::string_view without_ending(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

}  // namespace

SourceText::SourceText(std::string_view text) : text_(text) {
  starts_.push_back(text.substr(0, 3) == kByteOrderMark ? 3 : 0);
  for (std::size_t p = text.find('\n'); p != std::string_view::npos; p = text.find('\n', p + 1))
    starts_.push_back(p + 1);
}

std::string_view SourceText::line(int n) const {
  if (n < 1 || n > lines()) return {};
  const std::size_t start = starts_[n - 1];
  const std::size_t end = n < lines() ? starts_[n] - 1 : text_.size();
  return without_ending(text_.substr(start, end - start));
}

std::size_t SourceText::offset(int line, int column) const {
  if (line < 1 || line > lines() || column < 1) return std::string_view::npos;
  std::size_t p = starts_[line - 1];
  const std::size_t end = line < lines() ? starts_[line] : text_.size();
  for (int c = 1; c < column; ++c) {
    if (p >= end) return std::string_view::npos;
    const std::size_t n = utf8_length(text_, p);
    p += n > 0 ? n : 1;
  }
  return p <= end ? p : std::string_view::npos;
}

std::string_view SourceText::between(int line, int column, int end_line, int end_column) const {
  const std::size_t a = offset(line, column);
  const std::size_t b = offset(end_line, end_column);
  if (a == std::string_view::npos || b == std::string_view::npos || b < a) return {};
  return text_.substr(a, b - a);
}

void check_utf8_text(const SourceText& text, const std::string& name) {
  for (int n = 1; n <= text.lines(); ++n) {
    const std::string_view line = text.line(n);
    int column = 1;
    for (std::size_t p = 0; p < line.size(); ++column) {
      const auto u = static_cast<unsigned char>(line[p]);
      const std::size_t len = utf8_length(line, p);
      char what[64];
      if ((u < 0x20 && u != '\t') || u == 0x7f) {
        std::snprintf(what, sizeof what, "%s (byte 0x%02X)", u == 0 ? "NUL character" : "control character", u);
      } else if (len == 0) {
        std::snprintf(what, sizeof what, "byte 0x%02X is not valid UTF-8", u);
      } else {
        p += len;
        continue;
      }
      fail(name + ":" + std::to_string(n) + ":" + std::to_string(column),
           std::string(what) + ": a config file must be UTF-8 text (is this a binary file?); the line reads '" +
               escaped(line) + "'");
    }
  }
}

}  // namespace granhydro::config
