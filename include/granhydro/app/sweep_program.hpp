#pragma once
// `granhydro sweep CONFIG.toml`: the frequency sweep of BD11 §IV (src/app/sweep_program.cpp,
// docs/sweep.md). Host code only.
#include <string>
#include <vector>

namespace granhydro {

struct SweepOptions {
  std::string config_path;             // the base config with its [sweep] section
  std::vector<std::string> overrides;  // --set section.key=value, in order
  bool overwrite = false;              // replace another sweep in output.dir
  bool quiet = false;                  // no progress lines (tests)
};

// Exit codes as `run`'s (run_program.hpp); 0 once every frequency has its row. A stop (signal,
// wall limit) leaves the running frequency's checkpoint: the same command continues the sweep.
int sweep_program(const SweepOptions& options);

}  // namespace granhydro
