// The campaign (driver/campaign.hpp): the simulation stepped to what its schedule says is due
// (driver/schedule.hpp), the snapshots, checkpoints, history and cycle rows written then, and the
// console reports. What the program does with the outcome (exit codes, signals, the output
// folder) is src/app/'s.
#include "granhydro/driver/campaign.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "granhydro/config/config_file.hpp"
#include "granhydro/config/layer_mass.hpp"
#include "granhydro/diagnostics/snapshot_fields.hpp"
#include "granhydro/driver/campaign_logs.hpp"
#include "granhydro/driver/schedule.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/io/csv_log.hpp"
#include "granhydro/io/snapshot.hpp"
#include "granhydro/io/xdmf_series.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/version_info.hpp"

namespace granhydro {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const long v = long(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", v / 3600, v / 60 % 60, v % 60);
  return b;
}

// The layout of this program's ranks (one rank: the whole grid). Throws SolverError when it does not fit
// (the run program refuses such a layout earlier, with exit code 2).
Decomposition layout_of(const SimConfig& cfg, const CampaignOptions& opt, const Communicator& world) {
  try {
    return Decomposition::choose(world.size(), world.rank(), cfg.grid.nx, cfg.grid.ny, opt.ranks_x, opt.ranks_y);
  } catch (const std::invalid_argument& e) {
    throw SolverError(std::string("cannot decompose the grid over ") + std::to_string(world.size()) +
                      " ranks: " + e.what());
  }
}

class Runner {
 public:
  Runner(const SimConfig& cfg, const CampaignOptions& opt, const CheckpointState* restart)
      : opt_(opt),
        world_(Communicator::world()),
        root_(world_.root()),
        sim_(cfg, layout_of(cfg, opt_, world_), world_),
        dir_(cfg.output.dir),
        period_(sim_.plate().period()),
        t_end_(cfg.run.t_end > 0 ? cfg.run.t_end : cfg.run.cycles * period_),
        schedule_(cfg.output, period_, t_end_),
        config_text_(to_toml(cfg)) {
    if (restart) {
      const auto& s = restart->scalars;
      auto get = [&s](const char* k) {
        auto it = s.find(k);
        return it == s.end() ? 0.0 : it->second;
      };
      const Counters c = counters_from(get);
      snap_index_ = long(get("snapshot_index"));
      if (restart->conserved.empty()) {  // read by blocks: each rank its own (collective)
        CheckpointState mine = *restart;
        read_checkpoint_block(opt_.restart_path, file_block(), mine);
        sim_.restore(mine.conserved, restart->time, restart->step, restart->dt, c);
      } else {
        sim_.restore(restart->conserved, restart->time, restart->step, restart->dt, c);
      }
      if (root_) read_series();
      ma_since_history_ = get("ma_since_history");
      // a checkpoint without the key (older) gets the weight of its own state
      const double w = s.count("layer_weight") ? get("layer_weight") : sim_.totals().mass * cfg.drive.g;
      stats_ = CycleStats(period_, w);
      const auto named = [&get](const std::string& k) { return get(k.c_str()); };
      stats_.restore(named, c.fallback_cells);
      summary_.restore(named);
    } else {
      stats_ = CycleStats(period_, sim_.totals().mass * cfg.drive.g);
    }
    // the per-step layer statistics (three or four reductions a step) only where they are written
    sim_.set_per_step_diagnostics(period_ > 0 || cfg.output.history_steps > 0);
    // a restart keeps the rows up to its checkpoint (later ones were not reached); rank 0's files
    if (!root_) return;
    history_ =
        std::make_unique<CsvLog>(dir_ + "/history.csv", history_columns(), restart ? double(sim_.steps()) + 1 : -1.0);
    if (period_ > 0)
      cycles_ = std::make_unique<CsvLog>(dir_ + "/cycles.csv", cycle_columns(),
                                         restart ? double(stats_.current().cycle) : -1.0);
  }

  // Step, then whatever is due.
  CampaignResult run() {
    const auto t0 = Clock::now();
    const double t_start = sim_.time();
    const long step_start = sim_.steps();
    if (sim_.steps() == 0) {
      if (schedule_.snapshot_at_start()) snapshot();
      if (schedule_.history_at_start()) write_history();
    }
    print_start();
    CampaignResult result;
    while (!finished()) {
      sim_.step_towards(schedule_.plan(sim_.time()));
      tally_step();
      const double t = sim_.time();
      for (int n = schedule_.snapshots_due(t, sim_.steps()); n > 0; --n) snapshot();
      if (schedule_.history_due(sim_.steps())) write_history();
      if (schedule_.checkpoint_due(t)) checkpoint();
      if (root_ && !opt_.quiet && schedule_.progress_due(seconds_since(t0))) progress(t_start, step_start, t0);
      result = stop_if_asked(seconds_since(t0));
      if (result.end != CampaignEnd::finished) break;
    }
    if (result.end == CampaignEnd::finished) {
      // history first: the checkpoint then carries the per-step maximum already written
      if (schedule_.history_at_end(sim_.steps())) write_history();
      checkpoint();
    }
    summary(seconds_since(t0), sim_.steps() - step_start, result.end == CampaignEnd::finished);
    return result;
  }

 private:
  const SimConfig& cfg() const { return sim_.config(); }
  bool finished() const {
    return !(sim_.time() < t_end_) || (cfg().run.max_steps > 0 && sim_.steps() >= cfg().run.max_steps);
  }

  // What every step adds to: the largest Ma since the last history row, this process's step
  // tally, and the cycle in progress (its row, when the step closes it).
  void tally_step() {
    const StepInfo& step = sim_.last_step();
    ma_since_history_ = std::fmax(ma_since_history_, sim_.diagnostics().ma_1pct);
    run_steps_.add(sim_.last_dt_taken(), step.sts_stages, step.bound);
    if (period_ > 0 && stats_.add(sim_.time(), sim_.last_dt_taken(), sim_.diagnostics(), sim_.counters().fallback_cells,
                                  step.sts_stages, step.bound)) {
      summary_.add(stats_.done());
      if (root_) {
        cycles_->write(cycle_row(stats_.done()));
        write_cycle_summary();
      }
    }
  }

  // A signal or the wall clock stops every rank at the same step (mpirun forwards the signal to
  // each, not at the same instant; their clocks differ): the largest over the ranks. Either
  // writes a checkpoint first; `finished` when neither asks.
  CampaignResult stop_if_asked(double wall) {
    double stop[2] = {opt_.stop_request ? double(*opt_.stop_request) : 0.0,
                      schedule_.wall_limit_reached(wall) ? 1.0 : 0.0};
    if (world_.size() > 1) world_.max(stop, 2);
    if (stop[0] != 0) {
      const int sig = int(stop[0]);
      checkpoint();
      if (root_)
        std::fprintf(stderr, "granhydro: signal %d: checkpoint written to %s at step %ld; continue with\n  %s\n", sig,
                     ckpt_path_.c_str(), sim_.steps(), resume_hint().c_str());
      return {CampaignEnd::stop_request, sig};
    }
    if (stop[1] != 0 && !finished()) {
      checkpoint();
      if (root_)
        std::fprintf(stderr,
                     "granhydro: wall-time limit of %g s reached: checkpoint written to %s at step %ld; "
                     "continue with\n  %s\n",
                     cfg().output.wall_limit_s, ckpt_path_.c_str(), sim_.steps(), resume_hint().c_str());
      return {CampaignEnd::wall_limit, 0};
    }
    return {};
  }

  std::string resume_hint() const {
    return opt_.resume_hint.empty() ? "granhydro run --restart " + ckpt_path_ : opt_.resume_hint;
  }
  // Rewritten after every cycle: the last N cycles so far, consistent with cycles.csv after a kill.
  void write_cycle_summary() {
    CsvLog log(dir_ + "/cycles_summary.csv", summary_columns(), -1.0);
    for (const auto& row : summary_rows(summary_)) log.write(row);
  }

  void write_history() {
    const std::vector<CsvCell> row = history_row(sim_, ma_since_history_);  // reductions: every rank
    if (root_) history_->write(row);
    ma_since_history_ = 0;
  }

  void print_start() {
    if (!root_) return;
    const Grid& g = sim_.whole_grid();
    const Plate& p = sim_.plate();
    std::printf("granhydro: %s\n", version_string().c_str());
    std::printf("  grid %d x %d x %d (dx %.3g, dy %.3g, dz %.3g), %ld cells; output %s\n", g.nx, g.ny, g.nz, g.dx, g.dy,
                g.dz, g.cells(), dir_.c_str());
    if (world_.size() > 1) {
      std::printf("  MPI: %s, blocks of about %d x %d x %d cells; HDF5 files %s\n",
                  sim_.decomposition().describe().c_str(), sim_.grid().nx, sim_.grid().ny, sim_.grid().nz,
                  by_blocks_ ? "written by every rank (parallel HDF5)" : "gathered onto rank 0 (serial HDF5)");
      if (!kHostMemory)  // as BlockHalo decides
        std::printf("  MPI halo: %s\n", Communicator::accepts_device_memory()
                                            ? "device buffers handed to the CUDA-aware MPI"
                                            : "staged through host buffers (MPI not CUDA-aware)");
    }
    if (p.driven())
      std::printf("  plate: Gamma %.3g, f* %.3g, f %.4g, A %.4g, period %.4g; running to cycle %.4g (t = %.5g)\n",
                  p.Gamma, cfg().drive.fstar, p.f, p.A, period_, t_end_ / period_, t_end_);
    else
      std::printf("  no plate drive; running to t = %.5g\n", t_end_);
    if (cfg().problem.name == ProblemKind::shaken_layer && cfg().init.profile == InitProfile::hydrostatic)
      std::printf("  layer: %s\n", describe_layer_mass(cfg().drive).c_str());
    std::fflush(stdout);
  }

  void progress(double t_start, long step_start, Clock::time_point t0) {
    const double wall = seconds_since(t0), t = sim_.time();
    const double rate = double(sim_.steps() - step_start) * sim_.whole_grid().cells() / wall;
    const double eta = (t - t_start) > 0 ? wall / (t - t_start) * (t_end_ - t) : -1;
    if (period_ > 0)
      std::printf("[granhydro] cycle %.3f/%.3g ft %.3f step %ld dt %.3e | %.3g cell-updates/s | ETA %s\n", t / period_,
                  t_end_ / period_, std::fmod(t / period_, 1.0), sim_.steps(), sim_.last_dt(), rate, hms(eta).c_str());
    else
      std::printf("[granhydro] t %.5g/%.5g step %ld dt %.3e | %.3g cell-updates/s | ETA %s\n", t, t_end_, sim_.steps(),
                  sim_.last_dt(), rate, hms(eta).c_str());
    std::fflush(stdout);
  }

  // `finished`: the run reached its end; otherwise it stopped early (signal, wall-time limit).
  void summary(double wall, long steps, bool finished) {
    const double mass = sim_.totals().mass;  // a reduction: every rank
    if (!root_) return;
    const Counters& c = sim_.counters();
    const double updates = double(steps) * sim_.whole_grid().cells();
    std::printf("granhydro: %s at t = %.6g (cycle %.4g), step %ld: %ld steps in %s, %.3g cell-updates/s\n",
                finished ? "done" : "stopped early", sim_.time(), period_ > 0 ? sim_.time() / period_ : 0.0,
                sim_.steps(), steps, hms(wall).c_str(), wall > 0 ? updates / wall : 0.0);
    std::printf("  floors: nu %.0f cell-steps (mass added %.4g = %.3g%% of the layer), T %.0f; nu_cap hits %.0f\n",
                c.nu_floor_cells, c.mass_added, 100 * c.mass_added / std::fmax(mass, 1e-300), c.T_floor_cells,
                c.cap_cells);
    std::printf(
        "  floor energy added %.4g; positivity fallback: %.0f first-order cell updates, %.0f steps retaken "
        "with half the dt\n",
        c.energy_added, c.fallback_cells, c.step_retries);
    std::printf("  %s\n", run_steps_.text().c_str());
    if (summary_.cycles() > 0) {
      std::printf("  last %ld cycles (%ld to %ld; cycles_summary.csv) %14s %12s\n", summary_.cycles(),
                  summary_.first_cycle(), summary_.last_cycle(), "mean", "sd");
      for (const SummaryLine& l : summary_.lines()) std::printf("    %-40s %12.6g %12.6g\n", l.quantity, l.mean, l.sd);
      // Quantities 11 and 12: the plate row's share of the mass selected at each Ma_max.
      const double share = summary_.mean_of(11), share_contact = summary_.mean_of(12);
      if (share >= kWallSetShare || share_contact >= kWallSetShare)
        std::printf(
            "  note: the 1%%-mass Ma_max was set in the plate's row of cells (on average %.0f%% of the selected "
            "mass there; %.0f%% for the in-contact one): one under-resolved wall cell, not the layer's flow. "
            "See ma_max_wall_share in cycles.csv; a finer grid resolves it\n",
            100 * share, 100 * share_contact);
    }
    double total = 0;
    for (const auto& kv : sim_.kernel_times().seconds()) total += kv.second;
    std::printf("  %-20s %10s %7s\n", "kernel", "seconds", "share");
    for (const auto& kv : sim_.kernel_times().seconds())
      std::printf("  %-20s %10.3f %6.1f%%\n", kv.first.c_str(), kv.second, total > 0 ? 100 * kv.second / total : 0.0);
    std::fflush(stdout);
  }

  SnapshotMeta meta() const {
    const Plate& p = sim_.plate();
    SnapshotMeta m;
    m.time = sim_.time();
    m.step = sim_.steps();
    m.cycle = p.cycles(m.time);
    m.phase = m.cycle - std::floor(m.cycle);
    m.plate_z = p.height(m.time);
    m.plate_v = p.velocity(m.time);
    m.g_eff = p.gravity(m.time);
    m.config = config_text_;
    m.version = version_string();
    return m;
  }

  void snapshot() {
    char name[64];
    std::snprintf(name, sizeof name, "snap_%06ld.h5", snap_index_);
    auto fields = snapshot_fields(sim_.fields(), cfg().granular);
    ++snap_index_;
    if (by_blocks_) {
      write_snapshot_block(dir_ + "/" + name, file_block(), meta(), fields);  // collective
    } else {
      for (HostField& f : fields) f.data = sim_.whole_interior(f.data, 1, true);  // gathered onto rank 0
      if (root_) write_snapshot(dir_ + "/" + name, grid_shape(sim_.whole_grid()), meta(), fields);
    }
    if (!root_) return;
    series_.push_back(SeriesEntry{name, sim_.time(), snapshot_field_names()});
    write_xdmf_series(dir_ + "/snapshots.xmf", grid_shape(sim_.whole_grid()), series_);
    std::ofstream idx(dir_ + "/snapshots.txt", std::ios::app);
    char line[128];
    std::snprintf(line, sizeof line, "%s %.17g\n", name, sim_.time());
    idx << line;
    if (!idx.flush()) throw IoError("cannot write " + dir_ + "/snapshots.txt");
  }

  // On restart: the series up to the checkpoint's snapshot count (later ones were not reached).
  void read_series() {
    std::ifstream idx(dir_ + "/snapshots.txt");
    std::string name;
    double t;
    while (idx >> name >> t && long(series_.size()) < snap_index_)
      series_.push_back(SeriesEntry{name, t, snapshot_field_names()});
    idx.close();
    std::ofstream out(dir_ + "/snapshots.txt", std::ios::trunc);
    for (const auto& e : series_) {
      char line[128];
      std::snprintf(line, sizeof line, "%s %.17g\n", e.h5_file.c_str(), e.time);
      out << line;
    }
  }

  void checkpoint() {
    CheckpointState s;
    s.grid = grid_shape(sim_.whole_grid());
    s.nvar = kNCons;
    s.conserved = by_blocks_ ? sim_.conserved_block() : sim_.conserved(true);  // or gathered onto rank 0
    s.time = sim_.time();
    s.step = sim_.steps();
    s.dt = sim_.last_dt();
    save_counters(sim_.counters(), s.scalars);
    s.scalars["snapshot_index"] = double(snap_index_);
    s.scalars["ma_since_history"] = ma_since_history_;
    stats_.save(s.scalars);
    summary_.save(s.scalars);
    s.config = config_text_;
    s.version = version_string();
    if (by_blocks_)
      write_checkpoint_block(dir_ + "/checkpoint.h5", file_block(), s);  // collective
    else if (root_)
      write_checkpoint(dir_ + "/checkpoint.h5", s);
    ckpt_path_ = dir_ + "/checkpoint.h5";
    if (opt_.last_checkpoint) *opt_.last_checkpoint = ckpt_path_;
  }

  // This rank's block of the whole grid, for the files every rank writes together.
  FileBlock file_block() const {
    return granhydro::file_block(sim_.fields().grid, sim_.whole_grid(), world_.fortran_handle());
  }

  CampaignOptions opt_;
  Communicator world_;
  bool root_;  // rank 0 (the only one without MPI): it writes the text files and the console lines
  // Several ranks and a parallel HDF5: snapshots and checkpoints written by every rank, each its
  // block (MPI-IO); otherwise gathered onto rank 0, which writes them alone.
  bool by_blocks_ = world_.size() > 1 && block_writes_available();
  Simulation sim_;
  std::string dir_;
  double period_ = 0, t_end_ = 0;
  Schedule schedule_;
  const std::string config_text_;  // the resolved configuration (TOML), into every snapshot and checkpoint
  long snap_index_ = 0;
  std::vector<SeriesEntry> series_;
  std::unique_ptr<CsvLog> history_;
  std::unique_ptr<CsvLog> cycles_;
  CycleStats stats_;
  CycleSummary summary_{sim_.config().output.summary_cycles};  // the last N completed cycles
  StepTally run_steps_;                                        // the steps of this process, for the summary
  double ma_since_history_ = 0;  // the largest per-step 1%-mass Ma since the last history line
  std::string ckpt_path_;        // the last checkpoint written, empty before the first
};

}  // namespace

CampaignResult run_campaign(const SimConfig& cfg, const CheckpointState* restart, const CampaignOptions& opt) {
  Runner r(cfg, opt, restart);
  return r.run();
}

}  // namespace granhydro
