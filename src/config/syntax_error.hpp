#pragma once
// Messages for text that is not TOML, from toml++'s reason and position. toml++ says what is
// wrong ("leading zeroes are prohibited"); this adds where (file:line:column) and, when the line
// is a `key = value`, which key, so that the message reads like every other config error.
#include <string>
#include <string_view>

#include "toml_reader.hpp"

namespace granhydro::config {

// toml++'s description "Error while parsing decimal integer: leading zeroes are prohibited" as
// "leading zeroes are prohibited (while parsing a decimal integer)".
std::string toml_reason(std::string_view description);

// The whole message, e.g. "run.toml:3:9: grid.nx = 064: invalid TOML: leading zeroes are
// prohibited (while parsing a decimal integer)". An unquoted word for a key that takes a string
// or a boolean gets that key's own message instead ("strings are written in quotes").
std::string syntax_error_message(const SourceText& text, const std::string& name, int line, int column,
                                 std::string_view description);

// Whether text is a bare word that TOML does not read as a value (free_slip, True, abc): the
// usual slip of a string or boolean written without quotes or in the wrong case.
bool is_bare_word(std::string_view text);

}  // namespace granhydro::config
