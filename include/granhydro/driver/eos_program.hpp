#pragma once
// `granhydro eos-table`: the equation of state and transport coefficients over nu, with the same
// physics keys (and defaults) as a run: a config file and/or `--set granular.e=0.9` overrides go
// through the config parser, so the table shows exactly the coefficients the solver uses.
#include <string>
#include <vector>

namespace granhydro {

struct EosTableOptions {
  std::string config_path;             // optional TOML config (a run's; only [granular] matters)
  std::vector<std::string> overrides;  // --set section.key=value, in order
  double T = 1.0;                      // temperature of the table
  double nu_lo = 1e-3, nu_hi = 0.64;   // volume-fraction range, inclusive
  int rows = 25;
  bool linear = false;     // linear instead of logarithmic spacing in nu
  std::string csv;         // write CSV here ("-": CSV to stdout instead of the table)
  bool overwrite = false;  // allow replacing an existing CSV file
};

// Prints the table to stdout (and writes the CSV when asked). Exit codes: 0; 1 the CSV cannot be
// written; 2 bad options or config, or the CSV file exists and --overwrite was not given
// (nothing written).
int eos_table_program(const EosTableOptions& options);

}  // namespace granhydro
