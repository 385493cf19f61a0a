#pragma once
// The frequencies of a sweep ([sweep] of the config) and the folder each one runs in.
#include <string>
#include <vector>

#include "granhydro/config/run_config.hpp"

namespace granhydro {

struct SweepPoint {
  double fstar = 0;
  std::string folder;  // "fstar_0.2500": below the sweep's output.dir
};

// f* = fstar_min + i fstar_step, i = 0, 1, ... while <= fstar_max (a step's rounding forgiven:
// 0.2 + 6 x 0.05 is 0.5), each rounded to 1e-4 as its folder name. Throws ConfigError naming the
// key: fstar_max below fstar_min, more than 1000 frequencies, two that share a folder (a step
// below 1e-4), a pattern_phase other than 0, 0.25, 0.5, 0.75.
std::vector<SweepPoint> sweep_points(const SweepConfig& s);

// The run of one frequency: cfg at that f*, for spinup + measured cycles (run.t_end and
// run.max_steps cleared), its summary over the measured cycles, snapshots through the measured
// cycles at every whole cycle (pattern_phase 0) or quarter cycle, in its folder.
SimConfig sweep_run_config(const SimConfig& cfg, const SweepPoint& point);

}  // namespace granhydro
