#include "granhydro/io/cycle_log.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "granhydro/io/snapshot.hpp"

namespace granhydro {
namespace {
constexpr const char* kHeader =
    "cycle,steps,dt_mean,ma_max_1pct,plate_force_max,takeoff_phase,landing_phase,fallback_cells";

[[noreturn]] void fail(const std::string& path, const char* what) {
  throw IoError("cycle file " + path + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

CycleLog::CycleLog(const std::string& path, long keep_below_cycle) : path_(path) {
  std::vector<std::string> kept;
  if (keep_below_cycle >= 0) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line.rfind("cycle,", 0) == 0) continue;
      if (std::strtol(line.c_str(), nullptr, 10) < keep_below_cycle) kept.push_back(line);
    }
  }
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) fail(path, "cannot open");
  if (std::fprintf(f_, "%s\n", kHeader) < 0) fail(path, "write failed");
  for (const auto& l : kept)
    if (std::fprintf(f_, "%s\n", l.c_str()) < 0) fail(path, "write failed");
  if (std::fflush(f_) != 0) fail(path, "write failed");
}

CycleLog::~CycleLog() {
  if (f_) std::fclose(f_);
}

void CycleLog::write(const CycleRow& r) {
  if (std::fprintf(f_, "%ld,%ld,%.9g,%.6g,%.6g,%.6g,%.6g,%.0f\n", r.cycle, r.steps,
                   r.steps > 0 ? r.dt_sum / r.steps : 0.0, r.ma_max, r.plate_force_max, r.takeoff_phase,
                   r.landing_phase, r.fallback_cells) < 0 ||
      std::fflush(f_) != 0)
    fail(path_, "write failed");
}

}  // namespace granhydro
