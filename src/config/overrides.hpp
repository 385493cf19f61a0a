#pragma once
// `--set section.key=value`: one key changed after the file is read. The value is TOML, except
// that a string may be a bare word (--set walls.slip=free_slip), since shells make quotes awkward.
#include <string>

#include "where.hpp"

namespace granhydro::config {

// Applies one override to c and records it in `settings`; errors are placed at "--set TEXT".
void apply_override(const std::string& override_text, SimConfig& c, Settings& settings);

}  // namespace granhydro::config
