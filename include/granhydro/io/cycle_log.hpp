#pragma once
// cycles.csv: one row per completed plate cycle (diagnostics/cycle_stats), flushed as written.
#include <cstdio>
#include <string>

#include "granhydro/diagnostics/cycle_stats.hpp"

namespace granhydro {

class CycleLog {
 public:
  // Opens path; with `keep_below_cycle` >= 0 keeps the rows of earlier cycles (a restart), else
  // starts a new file. Throws IoError.
  CycleLog(const std::string& path, long keep_below_cycle);
  ~CycleLog();
  CycleLog(const CycleLog&) = delete;
  CycleLog& operator=(const CycleLog&) = delete;
  void write(const CycleRow& r);  // throws IoError

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace granhydro
