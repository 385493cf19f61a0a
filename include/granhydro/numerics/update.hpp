#pragma once
// The cell update of one (Runge-Kutta) stage: U = a U0 + b (U + dt (-div F + S)), with the sources
// S evaluated on the stage state: effective gravity on momentum and its work on energy, and the
// collisional energy loss gamma (the "energy-loss" physics, physics/granular.hpp).
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

struct StageParams {
  double dt = 0;
  double a = 0, b = 1;           // RK weights: Euler and RK2 stage 1 (0, 1); RK2 stage 2 (1/2, 1/2)
  double g_eff = 0;              // effective gravity at the stage time
  bool collisional_loss = true;  // gamma itself comes from W (PGAM), set by the primitives kernel
};

// Writes the admissible candidates (n > 0, internal energy > 0, finite) and flags the others in
// Fields::flag for the positivity fallback; returns the number of flagged cells.
double update_stage(const Fields& f, const StageParams& p);

}  // namespace granhydro
