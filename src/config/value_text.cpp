// Values as text, suggestions for names that are not in the key table (value_text.hpp), and to_toml.
#include "value_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "granhydro/config/config_file.hpp"

namespace granhydro::config {

// Shortest text that reads back to the same double. TOML needs a '.' or an exponent to make it
// a float, so "168" becomes "168.0"; integral values below 1e15 are written in full ("100000.0",
// not "1e+05"), which is exact because they are below 2^53.
std::string toml_double(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) {
    if (x == 0.0) return std::signbit(x) ? "-0.0" : "0.0";
    return std::to_string(static_cast<long long>(x)) + ".0";
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf and nan
  return s;
}

// The same for people: bounds in messages and docs read "(0, 1]", not "(0.0, 1.0]".
std::string plain_double(double x) {
  std::string s = toml_double(x);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string toml_string(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (u < 0x20 || u == 0x7f) {  // TOML forbids raw control characters in strings
          out += "\\u00";
          out += hex[u >> 4];
          out += hex[u & 15];
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string format_value(const KeyDef& d, const SimConfig& c) {
  return std::visit(
      Overloaded{[](int* p) { return std::to_string(*p); }, [](long* p) { return std::to_string(*p); },
                 [](std::uint64_t* p) { return std::to_string(*p); }, [](double* p) { return toml_double(*p); },
                 [](bool* p) { return std::string(*p ? "true" : "false"); },
                 [](std::string* p) { return toml_string(*p); },
                 [](const ChoiceRef& r) {
                   const int v = r.get(r.target);
                   for (const Choice& ch : *r.choices)
                     if (ch.value == v) return toml_string(ch.name);
                   return std::to_string(v);  // not a valid value; validate() reports it
                 }},
      field_of(d, c));
}

// An end at the largest double reads "inf" (no 309-digit numbers in messages).
std::string bound_text(const Bound& b) {
  if (b.other) return b.other;
  if (std::fabs(b.value) >= std::numeric_limits<double>::max()) return b.value < 0 ? "-inf" : "inf";
  return plain_double(b.value);
}

std::string range_text(const KeyDef& d) {
  const Bound& lo = d.lo;
  const Bound& hi = d.hi;
  if (lo.kind != Bound::none && hi.kind != Bound::none)
    return std::string(lo.kind == Bound::open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) +
           (hi.kind == Bound::open ? ")" : "]");
  if (lo.kind != Bound::none) return (lo.kind == Bound::open ? "> " : ">= ") + bound_text(lo);
  if (hi.kind != Bound::none) return (hi.kind == Bound::open ? "< " : "<= ") + bound_text(hi);
  return "";
}

std::string choice_list(const Choices& cs) {
  std::string s;
  for (const Choice& ch : cs) s += (s.empty() ? "" : ", ") + toml_string(ch.name);
  return s;
}

std::string must_be(const KeyDef& d, bool finite) {
  std::string range = range_text(d);
  if (!range.empty()) range = (range[0] == '(' || range[0] == '[' ? " in " : " ") + range;
  switch (type_of(d)) {
    case Type::integer: return "must be an integer" + range;
    case Type::real: return std::string("must be a ") + (finite ? "finite " : "") + "number" + range;
    case Type::boolean: return "must be true or false";
    case Type::string: return "must be a non-empty string";
    case Type::choice: return "must be one of " + choice_list(*choices_of(d));
  }
  return "";
}

std::string one_line(std::string_view text, std::size_t limit) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (std::size_t p = 0; p < text.size() && p < limit; ++p) {
    const auto u = static_cast<unsigned char>(text[p]);
    if (text[p] == '\n') {
      out += "\\n";
    } else if (text[p] == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += text[p];
    }
  }
  return text.size() > limit ? out + "..." : out;
}

// ---- suggestions for names that are not in the key table ----

namespace {

// Levenshtein distance with case ignored, so that a wrong case (lx for Lx, gamma for Gamma, the
// commonest typo of those keys) counts as no edit at all.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const auto lower = [](char ch) { return (ch >= 'A' && ch <= 'Z') ? char(ch - 'A' + 'a') : ch; };
      const std::size_t sub = diag + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      diag = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, sub});
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 3;
  for (const std::string& c : candidates) {
    const std::size_t dist = edit_distance(word, c);
    if (dist < best_d && dist < c.size()) {  // never suggest a name that shares no letter
      best_d = dist;
      best = c;
    }
  }
  return best;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string unknown_section_message(std::string_view name) {
  std::string hint = closest(name, section_names());
  hint = hint.empty() ? "" : "did you mean [" + hint + "]? ";
  return "unknown section [" + std::string(name) + "] (" + hint + "sections: " + join(section_names()) + ")";
}

std::string unknown_key_message(std::string_view section, std::string_view key) {
  // A key of another section beats a near miss here: "e" in [drive] is granular.e, not drive.H.
  std::string hint;
  for (const KeyDef& d : key_table())
    if (key == d.key) hint = "'" + std::string(key) + "' is a key of [" + d.section + "]; ";
  if (hint.empty()) {
    hint = closest(key, keys_of(section));
    if (!hint.empty()) hint = "did you mean '" + std::string(section) + "." + hint + "'? ";
  }
  return "unknown key '" + std::string(section) + "." + std::string(key) + "' (" + hint + "keys of [" +
         std::string(section) + "]: " + join(keys_of(section)) + ")";
}

std::string nested_table_message(std::string_view section, std::string_view table,
                                 const std::vector<std::string>& children) {
  const std::string name = std::string(section) + "." + std::string(table);
  for (const std::string& child : children) {
    const std::string dotted = std::string(table) + "." + child;
    const std::string hint = closest(dotted, keys_of(section));
    if (!hint.empty())
      return name + "." + child + ": tables nested deeper than section.key are not supported (did you mean '" +
             std::string(section) + "." + hint + "'?)";
  }
  return name + ": tables nested deeper than section.key are not supported (keys of [" + std::string(section) +
         "]: " + join(keys_of(section)) + ")";
}

}  // namespace granhydro::config

// ---- to_toml ----

namespace granhydro {

// The fully resolved configuration, every section and every key, as TOML that reads back to the
// same SimConfig bit for bit (each number in its shortest exact form, above). Written into every
// output and checkpoint, so that any file says how it was made.
std::string to_toml(const SimConfig& c) {
  std::string out = "# granhydro run configuration: every key (docs/config.md describes them)\n";
  for (const config::SectionDef& s : config::sections()) {
    out += std::string("\n[") + s.name + "]\n";
    for (const config::KeyDef& d : config::key_table())
      if (std::string_view(d.section) == s.name) out += std::string(d.key) + " = " + config::format_value(d, c) + "\n";
  }
  return out;
}

std::string config_value(const SimConfig& c, const std::string& key) {
  const config::KeyDef* d = config::find_key(key);
  if (!d) throw ConfigError("no key " + key);
  return config::format_value(*d, c);
}

}  // namespace granhydro
