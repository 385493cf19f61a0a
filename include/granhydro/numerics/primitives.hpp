#pragma once
// Conserved -> primitive state, with the positivity floors (counted, and the mass and energy they
// add reported) and the checks that stop a run on NaN or negative density.
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

struct FloorReport {
  double nu_floor_cells = 0;  // cells raised to the volume-fraction floor this call
  double mass_added = 0;      // particles those floors added
  double T_floor_cells = 0;   // cells raised to the temperature floor
  double energy_added = 0;    // energy the temperature floor added
  double cap_cells = 0;       // cells with nu above nu_cap (g0 continued linearly there)
  double bad_cells = 0;       // NaN/Inf anywhere or n <= 0: the run must stop
};

// W(interior) from U(interior); floors write back into U so that U and W agree.
// reuse_g0: a cell whose density is the last pass's (Fields::eos_cache) takes that pass's pow of g0
// (host backends; bit for bit what the pow gives). Only for a caller whose Granular is the one of
// that last pass (a Simulation's own steps).
FloorReport compute_primitives(const Fields& f, const Granular& g, const FloorConfig& floors, bool reuse_g0 = false);

// Interior index and values of the first bad cell (for the abort message); host, slow, rare.
struct BadCell {
  int i = -1, j = -1, k = -1;
  double u[kNCons] = {0, 0, 0, 0, 0};
};
BadCell find_bad_cell(const Fields& f);

}  // namespace granhydro
