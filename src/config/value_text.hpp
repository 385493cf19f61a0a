#pragma once
// Values as text: TOML for to_toml (exact, reads back bit for bit) and words for messages and
// docs ("must be an integer in [1, 100000]"). Locale-independent: <charconv>, never printf.
// With them the messages for names that are not in the key table, with the closest real name
// ("did you mean") and the list of what exists, so that a typo costs one look at the message.
// to_toml (config_file.hpp) is written here too, from format_value.
#include <string>
#include <string_view>
#include <vector>

#include "key_table.hpp"

namespace granhydro::config {

// Shortest text that reads back to the same double, always with a '.' or an exponent (TOML's
// mark of a float): 168 -> "168.0", 1e-6 -> "1e-06".
std::string toml_double(double x);
// The same for people: "(0, 1]", not "(0.0, 1.0]".
std::string plain_double(double x);
// A TOML basic string "..." with every character that needs it escaped.
std::string toml_string(const std::string& s);
// A member's value as TOML text, as to_toml writes it.
std::string format_value(const KeyDef& d, const SimConfig& c);

// The allowed interval in words: "(0, 1]", "> 0", "<= 1", or "" when unbounded.
std::string range_text(const KeyDef& d);
// "\"euler\", \"rk2\"".
std::string choice_list(const Choices& cs);
// "must be an integer in [1, 100000]", "must be one of "euler", "rk2"", ...; `finite` adds the
// word for the NaN and infinity cases.
std::string must_be(const KeyDef& d, bool finite = false);

// Text from a file shown inside a one-line message: control characters as escapes (\n, \t,
// \xNN), everything else as it is, at most `limit` bytes (then "...").
std::string one_line(std::string_view text, std::size_t limit = 80);

// ---- names that are not in the key table ----

// The closest candidate within two edits (case ignored), or "" when none is close.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& v);  // "a, b, c"

// "unknown section [gird] (did you mean [grid]? sections: grid, ...)"
std::string unknown_section_message(std::string_view name);
// "unknown key 'grid.nxx' (did you mean 'grid.nx'? keys of [grid]: ...)"; a key of another
// section is named as such ("'e' is a key of [granular]").
std::string unknown_key_message(std::string_view section, std::string_view key);
// A table inside a section, [grid.refine] or numerics.dt.max = ...: `children` are its keys. A
// dotted key that is a typo of a real key (dt.max for dt_max) gets that key suggested.
std::string nested_table_message(std::string_view section, std::string_view table,
                                 const std::vector<std::string>& children);

}  // namespace granhydro::config
