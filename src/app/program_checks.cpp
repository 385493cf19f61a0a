// Checks the `run` and `check` commands share, before anything is written.
#include "granhydro/app/program_checks.hpp"

#include <cstdio>

#include "granhydro/boundary/plate.hpp"
#include "granhydro/config/config_error.hpp"
#include "granhydro/driver/memory.hpp"

namespace granhydro {

int report_error(int code, const std::string& msg) {
  std::fprintf(stderr, "granhydro: error: %s\n", msg.c_str());
  return code;
}

// Checks a run's end condition and that its grid fits in memory, before anything is written.
void check_runnable(const SimConfig& c, bool restart) {
  const Plate p = Plate::from(c.drive);
  if (c.run.t_end <= 0 && !(p.driven() && c.run.cycles > 0) && c.run.max_steps <= 0)
    throw ConfigError("nothing to run: set run.cycles > 0 (with drive.Gamma > 0 and drive.g > 0), run.t_end > 0 "
                      "or run.max_steps > 0");
  if (c.run.t_end <= 0 && !p.driven() && c.run.max_steps > 0)
    throw ConfigError("run.max_steps alone needs an end time: set run.t_end > 0 (the plate is not driven)");
  check_memory(c, restart);
}

}  // namespace granhydro
