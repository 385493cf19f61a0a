#pragma once
// Messages for names that are not in the key table, with the closest real name ("did you mean")
// and the list of what exists, so that a typo costs one look at the message.
#include <string>
#include <string_view>
#include <vector>

namespace granhydro::config {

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
