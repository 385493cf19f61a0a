// granhydro command-line front end. Subcommands:
//   run CONFIG.toml [--set section.key=value ...] [--overwrite] | run --restart CHECKPOINT.h5
//   check CONFIG.toml [--set ...]   validate and print the resolved configuration
//   eos-table   the equation of state and transport coefficients over nu (CSV and a printed table)
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "granhydro/driver/run.hpp"
#include "granhydro/physics/eos_table.hpp"
#include "granhydro/version_info.hpp"

namespace {

struct EosOptions {
  double e = 0.7, T = 1.0, nu_lo = 1e-3, nu_hi = 0.64;
  int rows = 25;
  bool linear = false;
  std::string csv = "eos_table.csv";
};

int run_eos_table(const EosOptions& o) {
  granhydro::Granular g;
  g.e = o.e;
  const auto rows = granhydro::eos_table(g, o.T, o.nu_lo, o.nu_hi, o.rows, !o.linear);
  std::printf("Equation of state and transport at e = %g, T = %g (sigma = M = 1)\n", o.e, o.T);
  granhydro::print_eos_table(std::cout, rows);
  std::ofstream out(o.csv);
  granhydro::write_eos_csv(out, rows);
  out.close();
  if (!out) {
    std::fprintf(stderr, "error: could not write %s\n", o.csv.c_str());
    return 1;
  }
  std::printf("wrote %s (%d rows)\n", o.csv.c_str(), o.rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granhydro: continuum simulation of vertically oscillated granular layers"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print version, git commit, Kokkos version and backends");

  granhydro::RunOptions run;
  auto* cmd_run = app.add_subcommand("run", "Run a simulation from a TOML config, or continue one from a checkpoint");
  cmd_run->add_option("config", run.config_path, "TOML configuration file");
  cmd_run->add_option("--set", run.overrides, "override a key: section.key=value (repeatable)");
  cmd_run->add_option("--restart", run.restart_path, "continue from this checkpoint (its config is used)");
  cmd_run->add_flag("--overwrite", run.overwrite, "replace the run in an existing, non-empty output folder");
  cmd_run->add_flag("--quiet", run.quiet, "no progress lines");

  std::string check_path;
  std::vector<std::string> check_overrides;
  auto* cmd_check = app.add_subcommand("check", "Validate a config and print it fully resolved; runs nothing");
  cmd_check->add_option("config", check_path, "TOML configuration file")->required();
  cmd_check->add_option("--set", check_overrides, "override a key: section.key=value (repeatable)");

  EosOptions eos;
  auto* cmd_eos = app.add_subcommand("eos-table", "Tabulate p, c, mu, lambda, kappa, gamma, ell over nu");
  cmd_eos->add_option("--e", eos.e, "restitution coefficient")->check(CLI::Range(0.0, 1.0));
  cmd_eos->add_option("--T", eos.T, "granular temperature (M g sigma)")->check(CLI::PositiveNumber);
  cmd_eos->add_option("--nu-min", eos.nu_lo, "smallest volume fraction")->check(CLI::Range(1e-12, 0.65));
  cmd_eos->add_option("--nu-max", eos.nu_hi, "largest volume fraction")->check(CLI::Range(1e-12, 0.65));
  cmd_eos->add_option("--rows", eos.rows, "number of rows")->check(CLI::Range(1, 100000));
  cmd_eos->add_flag("--linear", eos.linear, "linear instead of logarithmic spacing in nu");
  cmd_eos->add_option("--csv", eos.csv, "CSV file to write");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    return app.exit(err) == 0 ? 0 : 2;
  }
  if (show_version) {
    std::printf("%s\n", granhydro::version_string().c_str());
    return 0;
  }
  if (*cmd_check) return granhydro::check_program(check_path, check_overrides);
  if (*cmd_run && run.config_path.empty() == run.restart_path.empty()) {
    std::fprintf(stderr, "granhydro: error: run needs either CONFIG.toml or --restart CHECKPOINT.h5, not both\n");
    return 2;
  }
  Kokkos::ScopeGuard guard(argc, argv);
  if (*cmd_run) return granhydro::run_program(run);
  if (*cmd_eos) return run_eos_table(eos);
  std::printf("%s\n", app.help().c_str());
  return 0;
}
