#pragma once
// Checks and policies the `run`, `sweep` and `check` commands share, before anything is written.
#include <string>

#include "granhydro/config/run_config.hpp"
#include "granhydro/driver/memory.hpp"

namespace granhydro {

// Prints "granhydro: error: msg" on stderr and returns code (the program's exit code).
int report_error(int code, const std::string& msg);

// That the grid (this rank's share of it) fits in memory; throws ConfigError.
void check_runnable(const SimConfig& c, bool restart = false, const RankShare& share = {});

// The files a run owns in its output folder: --overwrite (and a sweep starting a frequency
// afresh) removes these and nothing else.
bool run_owned_file(const std::string& name);

}  // namespace granhydro
