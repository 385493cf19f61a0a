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
    "cycle,steps,dt_mean,ma_max_1pct,plate_force_max,takeoff_phase,landing_phase,fallback_cells,sts_stages_mean";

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
  // then the share of the cycle's steps each limit bound: bound_acoustic, ..., bound_retry
  std::string header = kHeader;
  for (int b = 0; b < kStepBounds; ++b) header += std::string(",bound_") + step_bound_name(StepBound(b));
  if (std::fprintf(f_, "%s\n", header.c_str()) < 0) fail(path, "write failed");
  for (const auto& l : kept)
    if (std::fprintf(f_, "%s\n", l.c_str()) < 0) fail(path, "write failed");
  if (std::fflush(f_) != 0) fail(path, "write failed");
}

CycleLog::~CycleLog() {
  if (f_) std::fclose(f_);
}

void CycleLog::write(const CycleRow& r) {
  const double steps = r.steps > 0 ? double(r.steps) : 1.0;
  bool ok = std::fprintf(f_, "%ld,%ld,%.9g,%.6g,%.6g,%.6g,%.6g,%.0f,%.4g", r.cycle, r.steps, r.dt_sum / steps,
                         r.ma_max, r.plate_force_max, r.takeoff_phase, r.landing_phase, r.fallback_cells,
                         r.sts_stages / steps) >= 0;
  for (int b = 0; b < kStepBounds && ok; ++b) ok = std::fprintf(f_, ",%.4g", r.bound_steps[b] / steps) >= 0;
  if (!ok || std::fprintf(f_, "\n") < 0 || std::fflush(f_) != 0) fail(path_, "write failed");
}

}  // namespace granhydro
