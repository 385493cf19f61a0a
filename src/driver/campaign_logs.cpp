#include "granhydro/driver/campaign_logs.hpp"

#include <cmath>

#include "granhydro/driver/simulation.hpp"

namespace granhydro {

std::vector<std::string> history_columns() {
  return {"step",           "time",           "cycle",         "dt",           "mass",
          "momentum_x",     "momentum_y",     "momentum_z",    "energy",       "kinetic",
          "ma_1pct",        "ma_max_1pct",    "plate_force",   "nu_floor_cells", "floor_mass_added",
          "floor_energy_added", "T_floor_cells", "cap_cells",   "fallback_cells", "step_retries",
          "sts_stages",     "dt_bound"};
}

std::vector<CsvCell> history_row(Simulation& sim, double ma_max) {
  const Totals t = sim.totals();
  const Counters& c = sim.counters();
  const double ma = sim.mass_fraction_max(CellQuantity::mach);
  using C = CsvCell;
  return {C::count(double(sim.steps())),
          C::exact(sim.time()),
          C::digits_of(sim.plate().cycles(sim.time()), 9),
          C::digits_of(sim.last_dt(), 9),
          C::exact(t.mass),
          C::digits_of(t.momentum[0], 9),
          C::digits_of(t.momentum[1], 9),
          C::digits_of(t.momentum[2], 9),
          C::exact(t.energy),
          C::digits_of(t.kinetic, 9),
          C::digits_of(ma, 6),
          C::digits_of(std::fmax(ma, ma_max), 6),
          C::digits_of(sim.diagnostics().plate_force, 9),
          C::count(c.nu_floor_cells),
          C::digits_of(c.mass_added, 9),
          C::digits_of(c.energy_added, 9),
          C::count(c.T_floor_cells),
          C::count(c.cap_cells),
          C::count(c.fallback_cells),
          C::count(c.step_retries),
          C::count(sim.last_step().sts_stages),
          C::text(step_bound_name(sim.last_step().bound))};
}

std::vector<std::string> cycle_columns() {
  std::vector<std::string> c{"cycle",         "steps",         "dt_mean",        "ma_max_1pct",   "plate_force_max",
                             "takeoff_phase", "landing_phase", "fallback_cells", "sts_stages_mean"};
  // then the share of the cycle's steps each limit bound: bound_acoustic, ..., bound_retry
  for (int b = 0; b < kStepBounds; ++b) c.push_back(std::string("bound_") + step_bound_name(StepBound(b)));
  return c;
}

std::vector<CsvCell> cycle_row(const CycleRow& r) {
  const double steps = r.steps > 0 ? double(r.steps) : 1.0;
  using C = CsvCell;
  std::vector<CsvCell> row{C::count(double(r.cycle)),         C::count(double(r.steps)),
                           C::digits_of(r.dt_sum / steps, 9),  C::digits_of(r.ma_max, 6),
                           C::digits_of(r.plate_force_max, 6), C::digits_of(r.takeoff_phase, 6),
                           C::digits_of(r.landing_phase, 6),   C::count(r.fallback_cells),
                           C::digits_of(r.sts_stages / steps, 4)};
  for (int b = 0; b < kStepBounds; ++b) row.push_back(C::digits_of(r.bound_steps[b] / steps, 4));
  return row;
}

}  // namespace granhydro
