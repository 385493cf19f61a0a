// Suggestions for names that are not in the key table (suggest.hpp).
#include "suggest.hpp"

#include <algorithm>

#include "key_table.hpp"

namespace granhydro::config {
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
