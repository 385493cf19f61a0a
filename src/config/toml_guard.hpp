#pragma once
// Text that toml++ 3.3.0 must not be given. Its parser reaches undefined behaviour (a
// TOML_UNREACHABLE in its Unicode whitespace test) on a non-ASCII character where TOML expects
// whitespace, a key or a value: outside strings and comments, or right after a backslash in a
// """multi-line""" string (marzer/tomlplusplus#190, #295). Outside strings and comments such a
// character is never TOML anyway; the reader refuses it here, with its line and column, before
// toml++ reads the text. Delete this file once toml++ >= 3.4 is the oldest one supported.
#include <string>

#include "toml_reader.hpp"

namespace granhydro::config {

void check_non_ascii_placement(std::string_view text, const SourceText& lines, const std::string& name);

}  // namespace granhydro::config
