// The frequencies of a sweep and the configuration of each frequency's run.
#include "granhydro/config/sweep_plan.hpp"

#include <cmath>
#include <cstdio>

#include "granhydro/config/config_error.hpp"

namespace granhydro {

std::vector<SweepPoint> sweep_points(const SweepConfig& s) {
  if (std::fabs(s.pattern_phase * 4.0 - std::round(s.pattern_phase * 4.0)) > 1e-9) {
    char msg[160];
    std::snprintf(msg, sizeof msg,
                  "sweep.pattern_phase = %g: must be one of 0, 0.25, 0.5, 0.75 (the phases of the snapshot schedule)",
                  s.pattern_phase);
    throw ConfigError(msg);
  }
  if (s.fstar_max < s.fstar_min) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "sweep.fstar_max = %g is below sweep.fstar_min = %g: it must be >= fstar_min",
                  s.fstar_max, s.fstar_min);
    throw ConfigError(msg);
  }
  const double span = (s.fstar_max - s.fstar_min) / s.fstar_step;
  if (span > 999.0 + 1e-9)
    throw ConfigError("sweep.fstar_step = " + std::to_string(s.fstar_step) + " gives more than 1000 frequencies in [" +
                      std::to_string(s.fstar_min) + ", " + std::to_string(s.fstar_max) +
                      "]: raise it or narrow the range");
  const long n = long(std::floor(span + 1e-9)) + 1;
  std::vector<SweepPoint> points;
  for (long i = 0; i < n; ++i) {
    SweepPoint p;
    // Rounded to the folder's 4 decimals, so that a finer step later names the same f* exactly
    // (0.2 + 3 x 0.05 = 0.35000000000000003 and 0.2 + 15 x 0.01 = 0.35 are both 0.35).
    p.fstar = std::round((s.fstar_min + double(i) * s.fstar_step) * 1e4) / 1e4;
    char name[64];
    std::snprintf(name, sizeof name, "fstar_%.4f", p.fstar);
    p.folder = name;
    if (!points.empty() && points.back().folder == p.folder)
      throw ConfigError("sweep.fstar_step = " + std::to_string(s.fstar_step) +
                        " is too fine: two frequencies share the folder " + p.folder + " (the step must be >= 1e-4)");
    points.push_back(p);
  }
  return points;
}

SimConfig sweep_run_config(const SimConfig& cfg, const SweepPoint& point) {
  SimConfig c = cfg;
  const SweepConfig& s = cfg.sweep;
  c.drive.fstar = point.fstar;
  c.run.cycles = s.spinup_cycles + double(s.measured_cycles);
  c.run.t_end = 0.0;
  c.run.max_steps = 0;  // the measured cycles must all be run
  c.output.summary_cycles = s.measured_cycles;
  c.output.dir = cfg.output.dir + "/" + point.folder;
  // The pattern snapshots of the measured cycles: at every whole cycle, or every quarter cycle when
  // the pattern phase is another quarter (the schedule's snapshots fall on multiples of its interval).
  c.output.snapshot_phase = s.pattern_phase == 0.0 ? 1.0 : 0.25;
  c.output.snapshot_from = s.spinup_cycles;
  c.output.snapshot_to = s.spinup_cycles + double(s.measured_cycles);
  c.output.snapshot_steps = 0;
  return c;
}

}  // namespace granhydro
