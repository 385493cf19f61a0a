// Checks the `run` and `check` commands share, before anything is written.
#include "granhydro/app/program_checks.hpp"

#include <cstdio>

#include "granhydro/driver/memory.hpp"
#include "granhydro/parallel/communicator.hpp"

namespace granhydro {

int report_error(int code, const std::string& msg) {
  // Under mpirun every rank reaches the same error; rank 0 says it.
  if (Communicator::world().root()) std::fprintf(stderr, "granhydro: error: %s\n", msg.c_str());
  return code;
}

// That the grid fits in memory (the config's own checks, a run's end included, are config/'s:
// parse_config_* refused anything else already).
void check_runnable(const SimConfig& c, bool restart, const RankShare& share) { check_memory(c, restart, share); }

bool run_owned_file(const std::string& name) {
  const auto ends_with = [&name](const char* tail) {
    const std::string t(tail);
    return name.size() >= t.size() && name.compare(name.size() - t.size(), t.size(), t) == 0;
  };
  return name == "config.toml" || name == "history.csv" || name == "cycles.csv" || name == "cycles_summary.csv" ||
         name == "history.csv.old-columns" || name == "cycles.csv.old-columns" || name == "checkpoint.h5" ||
         name == "checkpoint.h5.tmp" || name == "snapshots.xmf" || name == "snapshots.txt" ||
         (name.rfind("snap_", 0) == 0 && (ends_with(".h5") || ends_with(".h5.tmp")));
}

}  // namespace granhydro
