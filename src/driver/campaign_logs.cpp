#include "granhydro/driver/campaign_logs.hpp"

#include <cmath>

#include "granhydro/driver/simulation.hpp"

namespace granhydro {

// The clock, the totals, the layer statistics, the counters, and how the step went.
std::vector<std::string> history_columns() {
  std::vector<std::string> c{"step", "time", "cycle", "dt"};
  for (const Named<Totals>& f : kTotalsSums) c.push_back(f.name);
  for (const char* name :
       {"ma_1pct", "ma_max_1pct", "dpdz_1pct", "dpdx_1pct", "ux_mass_mean", "ux_layer_mean", "z_cm", "plate_force"})
    c.push_back(name);
  for (const CounterField& f : kCounterFields) c.push_back(f.column);
  c.push_back("sts_stages");
  c.push_back("dt_bound");
  return c;
}

std::vector<CsvCell> history_row(Simulation& sim, double ma_max) {
  Totals t = sim.totals();
  const Counters& c = sim.counters();
  const StepDiagnostics& d = sim.state_diagnostics();
  const double ma = d.ma_1pct;
  using C = CsvCell;
  std::vector<CsvCell> row{C::count(double(sim.steps())), C::exact(sim.time()),
                           C::digits_of(sim.plate().cycles(sim.time()), 9), C::digits_of(sim.last_dt(), 9)};
  for (const Named<Totals>& f : kTotalsSums) row.push_back(C::digits_of(f.at(t), f.digits));
  for (const CsvCell& cell : {C::digits_of(ma, 6), C::digits_of(std::fmax(ma, ma_max), 6), C::digits_of(d.dpdz_1pct, 9),
                              C::digits_of(d.dpdx_1pct, 9), C::digits_of(d.ux_mass, 9), C::digits_of(d.ux_layer, 9),
                              C::digits_of(d.z_cm, 9), C::digits_of(d.plate_force, 9)})
    row.push_back(cell);
  for (const CounterField& f : kCounterFields)
    row.push_back(f.amount ? C::digits_of(c.*f.member, 9) : C::count(c.*f.member));
  row.push_back(C::count(sim.last_step().sts_stages));
  row.push_back(C::text(step_bound_name(sim.last_step().bound)));
  return row;
}

// kCycleRowFields' columns, then the share of the cycle's steps each limit bound: bound_acoustic, ..., bound_retry.
std::vector<std::string> cycle_columns() {
  std::vector<std::string> c;
  for (const CycleRowField& f : kCycleRowFields) c.push_back(f.column);
  for (int b = 0; b < kStepBounds; ++b) c.push_back(cycle_bound_column(b));
  return c;
}

std::vector<CsvCell> cycle_row(const CycleRow& r) {
  const double steps = r.steps > 0 ? double(r.steps) : 1.0;
  std::vector<CsvCell> row;
  for (const CycleRowField& f : kCycleRowFields) row.push_back(CsvCell::digits_of(f.written(r), f.digits));
  for (int b = 0; b < kStepBounds; ++b) row.push_back(CsvCell::digits_of(r.bound_steps[b] / steps, 4));
  return row;
}

std::vector<std::string> summary_columns() { return {"quantity", "mean", "sd", "cycles", "first_cycle", "last_cycle"}; }

std::vector<std::vector<CsvCell>> summary_rows(const CycleSummary& s) {
  using C = CsvCell;
  std::vector<std::vector<CsvCell>> rows;
  for (const SummaryLine& l : s.lines())
    rows.push_back({C::text(l.quantity), C::digits_of(l.mean, 9), C::digits_of(l.sd, 9), C::count(double(l.cycles)),
                    C::count(double(s.first_cycle())), C::count(double(s.last_cycle()))});
  return rows;
}

}  // namespace granhydro
