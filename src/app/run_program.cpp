// `granhydro run`: the program around a campaign (driver/campaign.hpp). Here live the policies a
// user meets on the command line: which output folder may be written (never another run's without
// --overwrite), what a restart may change, SIGINT/SIGTERM, and the exit codes.
#include "granhydro/app/run_program.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <stdexcept>

#include "folder_lock.hpp"
#include "granhydro/app/program_checks.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/driver/campaign.hpp"
#include "granhydro/driver/solver_error.hpp"
#include "granhydro/io/checkpoint.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"
#include "stop_signals.hpp"

namespace fs = std::filesystem;

namespace granhydro {
namespace {

// The folder a checkpoint lies in ("." for a bare file name).
fs::path folder_of(const std::string& file) {
  const fs::path p = fs::path(file).parent_path();
  return p.empty() ? fs::path(".") : p;
}

// The output folder made ready for the run: another run's is refused without --overwrite, and
// the files a run owns are removed with it. 0, or the exit code after the error was reported.
int prepare_folder(const SimConfig& cfg, const RunOptions& opt, bool restart, FolderLock& lock) {
  const std::string& dir = cfg.output.dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return report_error(
        1, "cannot create output folder " + dir + ": output.dir = \"" + dir + "\" exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) return report_error(1, "cannot create output folder " + dir + ": " + ec.message());
  // A live run holds its folder (folder_lock.hpp): a second run or a restart into it is refused
  // before anything there is touched, with or without --overwrite.
  const std::string busy = lock.take(dir);
  if (!busy.empty()) return report_error(2, busy);
  // A restart continues in its checkpoint's own folder; any other non-empty folder is another run's.
  const bool own_folder = restart && fs::equivalent(dir, folder_of(opt.restart_path), ec);
  if (!own_folder) {
    bool empty = true;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().filename() != FolderLock::file_name()) empty = false;
    if (!empty && !opt.overwrite)
      return report_error(
          2, "output folder " + dir + " exists and is not empty" +
                 (restart ? " and is not the checkpoint's (" + folder_of(opt.restart_path).string() + ")" : "") +
                 ": pass --overwrite to replace its run, or set output.dir (e.g. --set output.dir=\"" + dir + "-2\")");
    if (!empty)
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (run_owned_file(e.path().filename().string())) fs::remove(e.path(), ec);
  }
  std::ofstream out(dir + "/config.toml");
  out << to_toml(cfg);
  out.close();
  if (!out) return report_error(1, "cannot write to output folder " + dir + " (" + dir + "/config.toml)");
  return 0;
}

// The config (from its file or the checkpoint) read and checked, and the layout of the ranks:
// 0, or the exit code with its message in `why` (nothing printed here).
// ranks_on_node: how many of the program's ranks share this node's memory.
int load_run(const RunOptions& opt, int ranks_on_node, SimConfig& cfg, std::unique_ptr<CheckpointState>& restart,
             std::string& why) {
  try {
    if (!opt.restart_path.empty()) {
      try {
        // Decomposed with a parallel HDF5: all but the state now, each rank's block once the
        // layout is known (the campaign); no rank ever holds the whole state. Collective.
        const Communicator w = Communicator::world();
        restart = std::make_unique<CheckpointState>(w.size() > 1 && block_writes_available()
                                                        ? read_checkpoint_meta(opt.restart_path, w.fortran_handle())
                                                        : read_checkpoint(opt.restart_path));
      } catch (const IoError& e) {
        why = e.what();
        return 2;
      }
      // only run.*, output.* and numerics.rkl2_kernel may change, on the checkpoint's grid (config/validate.cpp)
      cfg = parse_restart_config(restart->config, opt.restart_path, opt.overrides, restart->grid.nx, restart->grid.ny,
                                 restart->grid.nz);
    } else {
      cfg = parse_config_file(opt.config_path, opt.overrides);
    }
  } catch (const ConfigError& e) {
    why = e.what();
    return 2;
  }
  const Communicator w = Communicator::world();
  RankShare share;
  try {  // the ranks' layout (--ranks-x/--ranks-y) must fit the grid; one rank always does
    const Decomposition d =
        Decomposition::choose(w.size(), w.rank(), cfg.grid.nx, cfg.grid.ny, opt.ranks_x, opt.ranks_y);
    const Block largest = d.block_of(0, cfg.grid.nx, cfg.grid.ny);  // the first blocks take the remainder
    share.nx = largest.nx;
    share.ny = largest.ny;
  } catch (const std::invalid_argument& e) {
    why = std::string("cannot decompose the grid over the MPI ranks: ") + e.what();
    return 2;
  }
  share.whole_outputs = !(w.size() > 1 && block_writes_available());
  share.ranks_on_node = ranks_on_node;
  try {
    check_runnable(cfg, restart != nullptr, share);  // this rank's block, times the ranks of its node
  } catch (const ConfigError& e) {
    why = e.what();
    return 2;
  }
  return 0;
}

}  // namespace

int run_program(const RunOptions& opt) {
  SimConfig cfg;
  std::unique_ptr<CheckpointState> restart;
  const Communicator world = Communicator::world();
  {
    // Under mpirun each rank reads and checks on its own (the memory check reads its own node; a
    // shared file system can fail one rank's read): every rank learns the worst verdict before
    // anything collective, and the lowest failing rank says why.
    std::string why;
    const int on_node = world.ranks_on_node();  // collective, so before any rank can fail
    double verdict[2] = {double(load_run(opt, on_node, cfg, restart, why)), 0.0};
    verdict[1] = verdict[0] != 0 ? -double(world.rank()) : -1e300;  // max: the lowest failing rank
    if (world.size() > 1) world.max(verdict, 2);
    if (verdict[0] != 0) {
      if (!why.empty() && -verdict[1] == double(world.rank()))
        std::fprintf(stderr, "granhydro: error: %s%s\n",
                     world.size() > 1 ? ("rank " + std::to_string(world.rank()) + ": ").c_str() : "", why.c_str());
      return int(verdict[0]);
    }
  }

  const std::string& dir = cfg.output.dir;
  std::error_code ec;
  // Rank 0 alone touches the folder, and every rank learns its verdict.
  FolderLock lock;  // held until the run returns (rank 0's)
  double prepared = world.root() ? prepare_folder(cfg, opt, restart != nullptr, lock) : 0;
  if (world.size() > 1) world.max(&prepared, 1);
  if (prepared != 0) return int(prepared);

  const StopSignals signals;
  int code = 0;
  std::string last_ckpt = fs::exists(dir + "/checkpoint.h5", ec) ? dir + "/checkpoint.h5" : "";
  try {
    CampaignOptions co;
    co.quiet = opt.quiet;
    co.stop_request = signals.request();
    co.last_checkpoint = &last_ckpt;
    co.ranks_x = opt.ranks_x;
    co.ranks_y = opt.ranks_y;
    co.restart_path = opt.restart_path;
    const CampaignResult r = run_campaign(cfg, restart.get(), co);
    code = r.end == CampaignEnd::finished ? 0 : r.end == CampaignEnd::wall_limit ? kExitStoppedEarly : 128 + r.signal;
  } catch (const SolverError& e) {
    code = report_error(3, std::string(e.what()) + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
  } catch (const IoError& e) {
    code = report_error(1, std::string(e.what()) + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
    if (!world.root()) std::fprintf(stderr, "granhydro: error on rank %d: %s\n", world.rank(), e.what());
    world.abort(code);                 // rank 0 alone writes: the others would wait for it forever
  } catch (const std::exception& e) {  // out of memory: std::bad_alloc, or Kokkos's runtime_error
    std::string what = e.what();
    what.erase(what.find_last_not_of(" \n") + 1);
    if (dynamic_cast<const std::bad_alloc*>(&e)) what = "out of memory: " + what;
    code = report_error(1, what + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
    if (!world.root()) std::fprintf(stderr, "granhydro: error on rank %d: %s\n", world.rank(), what.c_str());
    world.abort(code);  // one rank out of memory: the others would wait for it forever
  }
  return code;
}

}  // namespace granhydro
