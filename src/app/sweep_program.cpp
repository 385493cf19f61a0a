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
#include "granhydro/boundary/plate.hpp"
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

// The sweep's identity: its resolved config less the f* range (the list may change between calls;
// everything else must not, or the rows would not belong to one sweep), the folder (a sweep moved
// elsewhere continues there) and the keys that only say how to watch or bound the job.
std::string identity(SimConfig c) {
  c.output.dir = "";
  c.output.wall_limit_s = 0;
  c.output.progress_s = OutputConfig{}.progress_s;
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

// The sweep's own files in its folder.
bool sweep_file(const std::string& name) {
  return name == "sweep.toml" || name == "sweep.csv" || name == "sweep.h5" || name == "sweep.csv.tmp" ||
         name == "sweep.h5.tmp" || name == "sweep.toml.tmp";
}

// A frequency's folder, as sweep_points names them: fstar_<digits>.<4 digits>.
bool frequency_folder(const std::string& name) {
  if (name.rfind("fstar_", 0) != 0) return false;
  const std::string f = name.substr(6);
  const size_t dot = f.find('.');
  if (dot == std::string::npos || dot == 0 || f.size() - dot - 1 != 4) return false;
  for (size_t i = 0; i < f.size(); ++i)
    if (i != dot && (f[i] < '0' || f[i] > '9')) return false;
  return true;
}

// --overwrite of a sweep's folder: its own files, and in each frequency's folder the files a run
// owns (the folder removed once empty); nothing else is touched.
void remove_sweep(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (sweep_file(name)) fs::remove(e.path(), ec);
    if (frequency_folder(name) && fs::is_directory(e.path(), ec)) {
      for (const auto& f : fs::directory_iterator(e.path(), ec))
        if (run_owned_file(f.path().filename().string())) fs::remove(f.path(), ec);
      if (fs::is_empty(e.path(), ec)) fs::remove(e.path(), ec);
    }
  }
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
    const bool has_sweep = fs::exists(marker, ec);
    if (!has_sweep && !fs::is_empty(dir, ec))  // whose files these are is unknown: none is ours to replace
      return report_error(2, "output folder " + dir +
                                 " exists, is not empty and holds no sweep (no sweep.toml): set output.dir to a new "
                                 "or empty folder");
    if (has_sweep && opt.overwrite) remove_sweep(dir);
    if (has_sweep && !opt.overwrite) {
      std::string mine;
      try {
        mine = identity(parse_config_text(read_text(marker), marker));
      } catch (const ConfigError&) {
        mine = "";
      }
      resume = mine == identity(cfg);
      if (!resume)
        return report_error(
            2, "output folder " + dir + " holds another sweep: " +
                   (mine.empty() ? marker + " cannot be read" : "its " + first_difference(mine, identity(cfg))) +
                   "; pass --overwrite to replace it, or set output.dir");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) return report_error(1, "cannot create output folder " + dir + ": " + ec.message());

  const StopSignals signals;
  std::string last_ckpt;
  const std::string sweep_text = to_toml(cfg);
  try {
    fileutil::replace_file(marker, sweep_text, /*sync=*/true, marker);
    SweepTable table;
    if (resume) {
      try {
        table = read_sweep_csv(dir + "/sweep.csv");
      } catch (const IoError& e) {
        throw ConfigError(std::string(e.what()) + "; pass --overwrite to start the sweep again");
      }
    }
    if (!opt.quiet)
      std::printf("granhydro sweep: %zu frequencies at Gamma %g (%g spin-up + %ld measured cycles each) in %s%s\n",
                  points.size(), cfg.drive.Gamma, cfg.sweep.spinup_cycles, cfg.sweep.measured_cycles, dir.c_str(),
                  resume ? ", resumed" : "");
    const auto start = std::chrono::steady_clock::now();
    const auto seconds_since = [](std::chrono::steady_clock::time_point t0) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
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
        try {
          restart = std::make_unique<CheckpointState>(read_checkpoint(ckpt));
        } catch (const IoError& e) {
          throw ConfigError(std::string(e.what()) + "; pass --overwrite to start the sweep again");
        }
        const std::string theirs = identity(parse_config_text(restart->config, ckpt + " (its config)"));
        if (theirs != identity(run))
          throw ConfigError(ckpt + " is not this sweep's run of f* = " + std::to_string(p.fstar) + ": its " +
                            first_difference(theirs, identity(run)) + "; pass --overwrite to start the sweep again");
        last_ckpt = ckpt;
      } else {
        for (const auto& e : fs::directory_iterator(rdir, ec))
          if (run_owned_file(e.path().filename().string())) fs::remove(e.path(), ec);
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
      co.resume_hint = "granhydro sweep " + opt.config_path + (opt.overrides.empty() ? "" : " --set ...") +
                       "   (the same command: the sweep continues)";
      // output.wall_limit_s bounds the whole sweep: each run gets what is left of it.
      SimConfig bounded = run;
      if (cfg.output.wall_limit_s > 0) {
        const double left = cfg.output.wall_limit_s - seconds_since(start);
        if (left <= 0) {
          std::fprintf(stderr,
                       "granhydro sweep: wall-time limit of %g s reached before f* = %g; run the same "
                       "command again to continue the sweep\n",
                       cfg.output.wall_limit_s, p.fstar);
          return kExitStoppedEarly;
        }
        bounded.output.wall_limit_s = left;
      }
      // A run whose last checkpoint is its end (killed before its row was written) is measured as it is.
      const double t_end = run.run.cycles * Plate::from(run.drive).period();
      const bool done = restart && restart->time >= t_end * (1 - 1e-12);
      const CampaignResult r = done ? CampaignResult{} : run_campaign(bounded, restart.get(), co);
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
        const double spent = seconds_since(start);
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
    what.erase(what.find_last_not_of(" \n") + 1);
    if (dynamic_cast<const std::bad_alloc*>(&e)) what = "out of memory: " + what;
    return report_error(1, what + (last_ckpt.empty() ? "" : "\n  last good checkpoint: " + last_ckpt));
  }
}

}  // namespace granhydro
