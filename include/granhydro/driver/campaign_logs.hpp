#pragma once
// What history.csv, cycles.csv and cycles_summary.csv hold (docs/output.md): their columns and
// rows, made from the simulation's state and the cycle statistics. io/csv_log writes them.
#include <string>
#include <vector>

#include "granhydro/diagnostics/cycle_stats.hpp"
#include "granhydro/diagnostics/cycle_summary.hpp"
#include "granhydro/io/csv_log.hpp"

namespace granhydro {

class Simulation;

std::vector<std::string> history_columns();
// ma_max: the largest per-step 1%-mass Mach number since the previous row (this state included).
std::vector<CsvCell> history_row(Simulation& sim, double ma_max);

std::vector<std::string> cycle_columns();
std::vector<CsvCell> cycle_row(const CycleRow& r);

// One row per summarised quantity: its mean and standard deviation over the last N cycles.
std::vector<std::string> summary_columns();
std::vector<std::vector<CsvCell>> summary_rows(const CycleSummary& s);

}  // namespace granhydro
