// The TOML reader (toml_reader.hpp): toml++ for the syntax, the key table for the meaning; and the
// text of a config file, line by line and column by column.
#include "toml_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

// toml++ 3.3 asserts on some malformed input (e.g. "[&", marzer/tomlplusplus#294) where builds
// without NDEBUG would abort; past the assertion it reports a clean parse_error, as release builds
// do. So its assertions are off in every build.
#define TOML_ASSERT(expr) static_assert(true)
#include <toml++/toml.h>

#include "key_table.hpp"
#include "syntax_error.hpp"
#include "toml_guard.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

Value value_of(const toml::node& n) {
  Value v;
  switch (n.type()) {
    case toml::node_type::integer:
      v.kind = Value::Kind::integer;
      v.i = n.as_integer()->get();
      break;
    case toml::node_type::floating_point:
      v.kind = Value::Kind::real;
      v.d = n.as_floating_point()->get();
      break;
    case toml::node_type::boolean:
      v.kind = Value::Kind::boolean;
      v.b = n.as_boolean()->get();
      break;
    case toml::node_type::string:
      v.kind = Value::Kind::string;
      v.s = n.as_string()->get();
      break;
    case toml::node_type::array: v.kind = Value::Kind::array; break;
    case toml::node_type::table: v.kind = Value::Kind::table; break;
    default: v.kind = Value::Kind::date_time; break;  // date, time, date-time
  }
  return v;
}

// A value for a message when its text cannot be found (a position toml++ did not record).
std::string written_as(const Value& v) {
  switch (v.kind) {
    case Value::Kind::integer: return std::to_string(v.i);
    case Value::Kind::real: return toml_double(v.d);
    case Value::Kind::boolean: return v.b ? "true" : "false";
    case Value::Kind::string: return toml_string(v.s);
    default: return std::string("(") + kind_words(v.kind) + ")";
  }
}

bool before(const toml::source_position& a, const toml::source_position& b) {
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

// One thing found in the file, placed where it was written: a value for a key, or a problem (a
// name that is not in the key table, a table nested too deep). Problems wait in the list with the
// values, so that the first problem in reading order is the one reported, as a person reads.
struct Item {
  toml::source_position at;
  const KeyDef* key = nullptr;  // a value for this key, or
  const toml::node* node = nullptr;
  std::string problem;  // what is wrong here
};

class Walk {
 public:
  explicit Walk(const toml::table& root) {
    for (auto&& [k, n] : root) {
      if (const toml::table* t = n.as_table()) {
        section(k, *t);
      } else {
        top_level_value(k, n);
      }
    }
    std::stable_sort(items_.begin(), items_.end(), [](const Item& a, const Item& b) { return before(a.at, b.at); });
  }
  const std::vector<Item>& items() const { return items_; }

 private:
  void problem(const toml::key& k, std::string message) {
    items_.push_back(Item{k.source().begin, nullptr, nullptr, std::move(message)});
  }

  void section(const toml::key& k, const toml::table& t) {
    const SectionDef* s = find_section(k.str());
    if (!s) return problem(k, unknown_section_message(k.str()));
    for (auto&& [key, n] : t) {
      const KeyDef* d = find_key(s->name, key.str());
      const toml::table* sub = n.as_table();
      // A known key given an inline table is a value of the wrong type; any other table is a
      // level deeper than section.key.
      if (sub && (!d || !sub->is_inline())) {
        std::vector<std::string> children;
        for (auto&& [child, unused] : *sub) children.emplace_back(child.str());
        problem(key, nested_table_message(s->name, key.str(), children));
      } else if (!d) {
        problem(key, unknown_key_message(s->name, key.str()));
      } else {
        items_.push_back(Item{n.source().begin, d, &n, ""});
      }
    }
  }

  void top_level_value(const toml::key& k, const toml::node& n) {
    const std::string name(k.str());
    const toml::array* a = n.as_array();
    if (a && a->is_array_of_tables()) return problem(k, "arrays of tables are not supported: [[" + name + "]]");
    if (find_section(name))
      return problem(k, "'" + name + "' is a section, not a key: write its keys under a [" + name + "] header");
    std::string home;
    for (const KeyDef& d : key_table())
      if (name == d.key) home = std::string(" (it belongs in [") + d.section + "])";
    problem(k, "key '" + name + "' is outside any section" + home + "; put it under a [section] header");
  }

  std::vector<Item> items_;
};

std::string place(const std::string& name, const toml::source_position& p) {
  return name + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

// The value as written in the file, from toml++'s record of where it begins and ends.
std::string raw_text(const SourceText& src, const toml::node& n, const Value& v) {
  const toml::source_region& r = n.source();
  const std::string_view text = src.between(int(r.begin.line), int(r.begin.column), int(r.end.line), int(r.end.column));
  return text.empty() ? written_as(v) : one_line(text);
}

}  // namespace

void read_toml(const std::string& text, const std::string& name, SimConfig& c, Settings& settings) {
  const SourceText src(text);
  check_utf8_text(src, name);
  check_non_ascii_placement(text, src, name);
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(name));
  } catch (const toml::parse_error& e) {
    const toml::source_position& p = e.source().begin;
    fail("", syntax_error_message(src, name, int(p.line), int(p.column), e.description()));
  }
  const Walk walk(root);
  for (const Item& item : walk.items()) {
    const std::string where = place(name, item.at);
    if (!item.key) fail(where, item.problem);
    const Value v = value_of(*item.node);
    const std::string raw = raw_text(src, *item.node, v);
    assign(*item.key, c, v, raw, where);
    settings.record(*item.key, where, raw);
  }
}

ParsedValue parse_toml_value(std::string_view text) {
  ParsedValue r;
  try {
    const toml::table t = toml::parse("v = " + std::string(text));
    const toml::node* v = t.get("v");
    if (t.size() != 1 || !v) {
      r.error = "unexpected text after the value";
    } else {
      r.value = value_of(*v);
    }
  } catch (const toml::parse_error& e) {
    // The "v = " is ours, not the user's: no "(while parsing a key-value pair)".
    r.error = toml_reason(e.description());
    const std::string pair = " (while parsing a key-value pair)";
    if (r.error.size() > pair.size() && r.error.compare(r.error.size() - pair.size(), pair.size(), pair) == 0)
      r.error.resize(r.error.size() - pair.size());
  }
  return r;
}

// ---- the text of a config file ----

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
