// granhydro command-line front end. Subcommands:
//   run CONFIG.toml [--set section.key=value ...] [--overwrite] | run --restart CHECKPOINT.h5
//   sweep CONFIG.toml [--set ...] [--overwrite]   BD11's frequency sweep ([sweep]), resumable
//   check CONFIG.toml [--set ...]   validate and print the resolved configuration
//   eos-table [CONFIG.toml] [--set granular.e=0.9 ...]   the EOS and transport coefficients over nu
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>

#include "granhydro/app/install_location.hpp"
#include "granhydro/app/run_program.hpp"
#include "granhydro/app/sweep_program.hpp"
#include "granhydro/driver/eos_program.hpp"
#include "granhydro/driver/kokkos_session.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/version_info.hpp"

namespace {

int error(const std::string& msg) {
  std::fprintf(stderr, "granhydro: error: %s\n", msg.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  granhydro::MpiSession mpi(&argc, &argv);  // first: MPI_Init may consume its own arguments
  CLI::App app{"granhydro: continuum simulation of vertically oscillated granular layers"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version,
               "Print version, git commit, Kokkos version and backends; where installed, the build's options");

  granhydro::RunOptions run;
  auto* cmd_run = app.add_subcommand("run", "Run a simulation from a TOML config, or continue one from a checkpoint");
  cmd_run->add_option("config", run.config_path, "TOML configuration file");
  cmd_run->add_option("--set", run.overrides, "override a key: section.key=value (repeatable)");
  cmd_run->add_option("--restart", run.restart_path,
                      "continue from this checkpoint with its config; only run.*, output.* and numerics.rkl2_kernel "
                      "may be --set");
  cmd_run->add_flag("--overwrite", run.overwrite, "replace the run in an existing, non-empty output folder");
  cmd_run->add_flag("--quiet", run.quiet, "no progress lines");
  cmd_run->add_option("--ranks-x", run.ranks_x, "under mpirun: ranks across x (default: chosen)")
      ->check(CLI::PositiveNumber);
  cmd_run->add_option("--ranks-y", run.ranks_y, "under mpirun: ranks across y (default: chosen)")
      ->check(CLI::PositiveNumber);

  granhydro::SweepOptions sweep;
  auto* cmd_sweep = app.add_subcommand(
      "sweep", "Run BD11's frequency sweep of a config's [sweep] section into one table; again to resume");
  cmd_sweep->add_option("config", sweep.config_path, "TOML configuration file with a [sweep] section")->required();
  cmd_sweep->add_option("--set", sweep.overrides, "override a key: section.key=value (repeatable)");
  cmd_sweep->add_flag("--overwrite", sweep.overwrite,
                      "start the sweep in the output folder afresh (its own files only)");
  cmd_sweep->add_flag("--quiet", sweep.quiet, "no progress lines");

  std::string check_path;
  std::vector<std::string> check_overrides;
  auto* cmd_check = app.add_subcommand("check", "Validate a config and print it fully resolved; runs nothing");
  cmd_check->add_option("config", check_path, "TOML configuration file")->required();
  cmd_check->add_option("--set", check_overrides, "override a key: section.key=value (repeatable)");

  granhydro::EosTableOptions eos;
  std::string eos_e;
  auto* cmd_eos = app.add_subcommand(
      "eos-table", "Print p, c, mu, lambda, kappa, gamma, ell over nu, with a run's physics keys and defaults");
  cmd_eos->add_option("config", eos.config_path, "TOML configuration file (its [granular] section is used)");
  cmd_eos->add_option("--set", eos.overrides, "override a key: section.key=value, e.g. granular.e=0.9 (repeatable)");
  cmd_eos->add_option("--e", eos_e, "restitution coefficient: short for --set granular.e=E");
  cmd_eos->add_option("--T", eos.T, "granular temperature (M g sigma); default 1");
  cmd_eos->add_option("--nu-min", eos.nu_lo, "smallest volume fraction; default 0.001");
  cmd_eos->add_option("--nu-max", eos.nu_hi, "largest volume fraction; default 0.64");
  cmd_eos->add_option("--rows", eos.rows, "number of rows; default 25");
  cmd_eos->add_flag("--linear", eos.linear, "linear instead of logarithmic spacing in nu");
  cmd_eos->add_option("--csv", eos.csv, "also write the table as CSV to this file ('-': CSV on stdout instead)");
  cmd_eos->add_flag("--overwrite", eos.overwrite, "replace an existing CSV file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    return app.exit(err) == 0 ? 0 : 2;
  }
  if (show_version) {
    std::printf("%s\n%s\n", granhydro::version_string().c_str(), granhydro::install_description().c_str());
    // The thread binding Kokkos would otherwise warn about at every start (driver/kokkos_session.cpp).
    const char* bind = std::getenv("OMP_PROC_BIND");
    const char* places = std::getenv("OMP_PLACES");
    std::printf(
        "threads: OMP_PROC_BIND=%s, OMP_PLACES=%s; for speed set OMP_PROC_BIND=spread OMP_PLACES=threads "
        "(KOKKOS_DISABLE_WARNINGS=OFF shows Kokkos's own start-up advice)\n",
        bind ? bind : "(unset)", places ? places : "(unset)");
    return 0;
  }
  // Allocation failures (std::bad_alloc, Kokkos's allocation exceptions) and anything else thrown
  // end in one clean message, never in std::terminate.
  try {
    if (*cmd_check) return granhydro::check_program(check_path, check_overrides);
    if (*cmd_eos) {
      if (!eos_e.empty()) eos.overrides.insert(eos.overrides.begin(), "granular.e=" + eos_e);
      return granhydro::eos_table_program(eos);
    }
    if (*cmd_run && run.config_path.empty() == run.restart_path.empty()) {
      std::fprintf(stderr, "granhydro: error: run needs either CONFIG.toml or --restart CHECKPOINT.h5, not both\n");
      return 2;
    }
    const granhydro::Communicator world = granhydro::Communicator::world();
    if (*cmd_sweep && world.size() > 1) {
      // The sweep's table and folders are written for one rank: refuse rather than let every rank
      // run the whole sweep into the same folders.
      if (world.root())
        std::fprintf(stderr,
                     "granhydro: error: started on %d MPI ranks, but the sweep command runs on one rank so far "
                     "(docs/parallel.md); start it without mpirun, or with -n 1\n",
                     world.size());
      return 2;
    }
    if (*cmd_run) {
      granhydro::KokkosSession kokkos(argc, argv);
      return granhydro::run_program(run);
    }
    if (*cmd_sweep) {
      granhydro::KokkosSession kokkos(argc, argv);
      return granhydro::sweep_program(sweep);
    }
  } catch (const std::bad_alloc& e) {
    return error(std::string("out of memory: ") + e.what());
  } catch (const std::exception& e) {
    return error(e.what());
  }
  std::printf("%s\n", app.help().c_str());
  return 0;
}
