#pragma once
// The history file: one CSV line of global sums and counters every N steps, flushed as written so
// a killed run keeps every line up to the kill.
#include <cstdio>
#include <string>

#include "granhydro/driver/simulation.hpp"

namespace granhydro {

class HistoryWriter {
 public:
  // Opens path for appending; with `keep_until_step` >= 0, first drops the lines of steps after it
  // (a restart continues the file from its checkpoint). Throws IoError.
  HistoryWriter(const std::string& path, long keep_until_step);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // ma_max: the largest 1%-mass Mach number of the steps since the previous line (the line's own
  // state is included). Throws IoError (disk full included).
  void write(Simulation& sim, double ma_max = 0.0);

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace granhydro
