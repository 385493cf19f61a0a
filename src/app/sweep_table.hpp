#pragma once
// The table of a frequency sweep (docs/sweep.md): one row per finished f*, written as sweep.csv
// and sweep.h5 in the sweep's folder after every frequency, each file replaced whole (write,
// fsync, rename), so a kill leaves the previous table or the new one.
#include <map>
#include <string>
#include <vector>

#include "granhydro/config/run_config.hpp"
#include "granhydro/config/sweep_plan.hpp"

namespace granhydro {

// The columns, in order; the first is the run's folder, the others are numbers.
const std::vector<std::string>& sweep_columns();

// A row as the text of its cells (numbers as written, so rows read back are written back
// unchanged), keyed by the folder, ordered by f*.
using SweepRow = std::vector<std::string>;
using SweepTable = std::map<std::string, SweepRow>;

// The row of a finished frequency's run, from its cycles_summary.csv and its pattern snapshots.
// Throws IoError for a missing or unreadable file.
SweepRow measure_sweep_run(const SimConfig& run_cfg, const SweepConfig& sweep, const SweepPoint& point);

// The rows of an existing sweep.csv (none if there is no file); IoError if its header is not ours.
SweepTable read_sweep_csv(const std::string& path);

// Write sweep.csv and sweep.h5 into folder (rows in f* order; config: the sweep's resolved TOML).
void write_sweep_table(const std::string& folder, const SweepTable& rows, const std::string& config);

}  // namespace granhydro
