#pragma once
// Checks the `run` and `check` commands share, before anything is written.
#include <string>

#include "granhydro/config/run_config.hpp"

namespace granhydro {

// Prints "granhydro: error: msg" on stderr and returns code (the program's exit code).
int report_error(int code, const std::string& msg);

// That the grid fits in memory; throws ConfigError.
void check_runnable(const SimConfig& c, bool restart = false);

}  // namespace granhydro
