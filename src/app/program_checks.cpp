// Checks the `run` and `check` commands share, before anything is written.
#include "granhydro/app/program_checks.hpp"

#include <cstdio>

#include "granhydro/driver/memory.hpp"

namespace granhydro {

int report_error(int code, const std::string& msg) {
  std::fprintf(stderr, "granhydro: error: %s\n", msg.c_str());
  return code;
}

// That the grid fits in memory (the config's own checks, a run's end included, are config/'s:
// parse_config_* refused anything else already).
void check_runnable(const SimConfig& c, bool restart) { check_memory(c, restart); }

}  // namespace granhydro
