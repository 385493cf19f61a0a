// `granhydro sweep`: BD11 §IV's frequency sweep. One run per f* (config/sweep_plan.hpp), each in
// its own folder below output.dir, then one row of the table (sweep_table.hpp). Resumable: the
// same command again skips the frequencies in sweep.csv, continues an unfinished one from its
// checkpoint and starts the rest; the f* list may grow or shrink between calls, every other key
// must stay the sweep's (sweep.toml).
#include "granhydro/app/sweep_program.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>

#include "granhydro/app/program_checks.hpp"
#include "granhydro/app/run_program.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/config/sweep_plan.hpp"
#include "granhydro/driver/campaign.hpp"
#include "granhydro/driver/solver_error.hpp"
#include "granhydro/io/checkpoint.hpp"
#include "granhydro/io/durable_file.hpp"
#include "stop_signals.hpp"
#include "sweep_table.hpp"

namespace fs = std::filesystem;

namespace granhydro {
namespace {

// The sweep's identity: its resolved config with the f* range left out (the list may change
// between calls; everything else must not, or the rows would not belong to one sweep), and the
// folder (a sweep moved elsewhere continues there).
std::string identity(SimConfig c) {
  c.output.dir = "";
  c.sweep.fstar_min = SweepConfig{}.fstar_min;
  c.sweep.fstar_max = SweepConfig{}.fstar_max;
  c.sweep.fstar_step = SweepConfig{}.fstar_step;
  return to_toml(c);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first key whose line differs between two resolved configs (for the refusal's message).
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string la, lb, section;
  while (std::getline(x, la) && std::getline(y, lb)) {
    if (!la.empty() && la[0] == '[') section = la.substr(1, la.find(']') - 1);
    if (la != lb) return section + "." + la.substr(0, la.find(' ')) + " (was: " + la + ", now: " + lb + ")";
  }
  return "the key list";
}

bool sweep_owned(const std::string& name) {
  return name == "sweep.toml" || name == "sweep.csv" || name == "sweep.h5" || name == "sweep.csv.tmp" ||
         name == "sweep.h5.tmp" || name == "sweep.toml.tmp" || name.rfind("fstar_", 0) == 0;
}

// Files a run owns in its folder (run_program's list): removed before a fresh start there.
bool run_owned(const std::string& name) {
  return name == "config.toml" || name == "history.csv" || name == "cycles.csv" || name == "cycles_summary.csv" ||
         name == "checkpoint.h5" || name == "checkpoint.h5.tmp" || name == "snapshots.xmf" || name == "snapshots.txt" ||
         (name.rfind("snap_", 0) == 0 && name.size() > 3 && name.substr(name.size() - 3) == ".h5");
}

std::string clock_text(double s) {
  char b[32];
  const long t = long(s + 0.5);
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

}  // namespace

int sweep_program(const SweepOptions& opt) {
  SimConfig cfg;
  std::vector<SweepPoint> points;
  try {
    cfg = parse_config_file(opt.config_path, opt.overrides);
    points = sweep_points(cfg.sweep);
    for (const SweepPoint& p : points) {
      const SimConfig run = sweep_run_config(cfg, p);
      validate(run);
      check_runnable(run);
    }
  } catch (const ConfigError& e) {
    return report_error(2, e.what());
  }

  const std::string& dir = cfg.output.dir;
  const std::string marker = dir + "/sweep.toml";
  std::error_code ec;
  bool resume = false;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      return report_error(
          1, "cannot create output folder " + dir + ": output.dir = \"" + dir + "\" exists and is not a folder");
    if (fs::exists(marker, ec)) {
      std::string mine;
      try {
        mine = identity(parse_config_text(read_text(marker), marker));
      } catch (const ConfigError& e) {
        mine = "";
      }
      resume = mine == identity(cfg);
      if (!resume && !opt.overwrite)
        return report_error(
            2, "output folder " + dir + " holds another sweep: " +
                   (mine.empty() ? marker + " cannot be read" : "its " + first_difference(mine, identity(cfg))) +
                   "; pass --overwrite to replace it, or set output.dir");
    } else if (!fs::is_empty(dir, ec) && !opt.overwrite) {
      return report_error(2, "output folder " + dir +
                                 " exists, is not empty and holds no sweep: pass --overwrite to replace the sweep "
                                 "files in it, or set output.dir");
    }
    if (!resume)
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (sweep_owned(e.path().filename().string())) fs::remove_all(e.path(), ec);
  }
  fs::create_directories(dir, ec);
  if (ec) return report_error(1, "cannot create output folder " + dir + ": " + ec.message());

  const StopSignals signals;
  std::string last_ckpt;
  const std::string sweep_text = to_toml(cfg);
  try {
    fileutil::replace_file(marker, sweep_text, /*sync=*/true, marker);
    SweepTable table = resume ? read_sweep_csv(dir + "/sweep.csv") : SweepTable{};
    if (!opt.quiet)
      std::printf("granhydro sweep: %zu frequencies at Gamma %g (%g spin-up + %ld measured cycles each) in %s%s\n",
                  points.size(), cfg.drive.Gamma, cfg.sweep.spinup_cycles, cfg.sweep.measured_cycles, dir.c_str(),
                  resume ? ", resumed" : "");
    const auto start = std::chrono::steady_clock::now();
    int ran = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const SweepPoint& p = points[i];
      if (table.count(p.folder)) {
        if (!opt.quiet)
          std::printf("sweep: f* = %g (%zu of %zu) done before: %s/ kept\n", p.fstar, i + 1, points.size(),
                      p.folder.c_str());
        continue;
      }
      const SimConfig run = sweep_run_config(cfg, p);
      const std::string rdir = run.output.dir, ckpt = rdir + "/checkpoint.h5";
      std::unique_ptr<CheckpointState> restart;
      if (fs::exists(ckpt, ec)) {
        restart = std::make_unique<CheckpointState>(read_checkpoint(ckpt));
        if (identity(parse_config_text(restart->config, ckpt + " (its config)")) != identity(run))
          throw IoError(ckpt + " is not this sweep's run of f* = " + std::to_string(p.fstar) +
                        " (its config differs): pass --overwrite to start the sweep again");
        last_ckpt = ckpt;
      } else {
        for (const auto& e : fs::directory_iterator(rdir, ec))
          if (run_owned(e.path().filename().string())) fs::remove(e.path(), ec);
        fs::create_directories(rdir, ec);
        if (ec) throw IoError("cannot create " + rdir + ": " + ec.message());
        fileutil::replace_file(rdir + "/config.toml", to_toml(run), /*sync=*/false, rdir + "/config.toml");
        last_ckpt.clear();
      }
      if (!opt.quiet)
        std::printf("sweep: f* = %g (%zu of %zu) in %s/%s\n", p.fstar, i + 1, points.size(), rdir.c_str(),
                    restart ? ", continued from its checkpoint" : "");
      std::fflush(stdout);
      CampaignOptions co;
      co.quiet = opt.quiet;
      co.stop_request = signals.request();
      co.last_checkpoint = &last_ckpt;
      const CampaignResult r = run_campaign(run, restart.get(), co);
      if (r.end != CampaignEnd::finished) {
        std::fprintf(stderr,
                     "granhydro sweep: stopped during f* = %g (checkpoint %s); run the same command again to "
                     "continue the sweep\n",
                     p.fstar, last_ckpt.c_str());
        return r.end == CampaignEnd::wall_limit ? kExitStoppedEarly : 128 + r.signal;
      }
      table[p.folder] = measure_sweep_run(run, cfg.sweep, p);
      write_sweep_table(dir, table, sweep_text);
      ++ran;
      if (!opt.quiet) {
        const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        size_t left = 0;
        for (size_t j = i + 1; j < points.size(); ++j) left += table.count(points[j].folder) ? 0 : 1;
        std::printf("sweep: f* = %g done; %s so far, %zu to go, ETA %s (if each takes as long)\n", p.fstar,
                    clock_text(spent).c_str(), left, clock_text(spent / ran * double(left)).c_str());
      }
    }
    if (!opt.quiet) std::printf("granhydro sweep: done: %s/sweep.csv and sweep.h5\n", dir.c_str());
    return 0;
  } catch (const ConfigError& e) {
    return report_error(2, e.what());
  } catch (const SolverError& e) {
    return report_error(3, std::string(e.what()) + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
  } catch (const IoError& e) {
    return report_error(1, std::string(e.what()) + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
  } catch (const std::exception& e) {
    std::string what = e.what();
    if (dynamic_cast<const std::bad_alloc*>(&e)) what = "out of memory: " + what;
    return report_error(1, what + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
  }
}

}  // namespace granhydro
