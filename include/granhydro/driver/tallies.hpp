#pragma once
// What the driver tallies, each struct's numbers as one list (driver/named_values.hpp): the run's
// counters with their checkpoint keys and history.csv columns, the reports the kernels hand back
// and the counters they add to, and the sums, minima and maxima taken over the ranks. A new
// number is one row here; +=, the rank reductions, the checkpoint and the history follow.
#include <iterator>
#include <map>
#include <string>

#include "granhydro/diagnostics/totals.hpp"
#include "granhydro/driver/named_values.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "granhydro/numerics/timestep.hpp"

namespace granhydro {

// Accumulated since the start of the run (and carried through checkpoints).
// Mass and energy are what actually entered the state: a floor applied between RK stages counts
// with the weight the final combination gives it (1/2 for SSP-RK2), so mass_added is the measured
// change of the total mass. Cell counts are events (every cell raised, at every stage).
struct Counters {
  double nu_floor_cells = 0, mass_added = 0, T_floor_cells = 0, energy_added = 0, cap_cells = 0;
  double fallback_cells = 0;  // cell updates redone first-order by the positivity fallback
  double step_retries = 0;    // steps retaken with half the dt (fallback still inadmissible)
};

// A counter: its checkpoint key, its history.csv column, and whether it is an amount (of mass or
// energy: weighted as above, written with 9 digits) or a count of events (never weighted; a whole
// number).
struct CounterField {
  const char* key;
  const char* column;
  double Counters::*member;
  bool amount;
};
// In history.csv's order.
inline constexpr CounterField kCounterFields[] = {
    {"nu_floor_cells", "nu_floor_cells", &Counters::nu_floor_cells, false},
    {"mass_added", "floor_mass_added", &Counters::mass_added, true},
    {"energy_added", "floor_energy_added", &Counters::energy_added, true},
    {"T_floor_cells", "T_floor_cells", &Counters::T_floor_cells, false},
    {"cap_cells", "cap_cells", &Counters::cap_cells, false},
    {"fallback_cells", "fallback_cells", &Counters::fallback_cells, false},
    {"step_retries", "step_retries", &Counters::step_retries, false},
};

inline Counters& operator+=(Counters& into, const Counters& c) {
  for (const CounterField& f : kCounterFields) into.*f.member += c.*f.member;
  return into;
}

// For checkpoints: the counters as named numbers, and back (a key an older checkpoint lacks reads
// as 0 through `get`).
inline void save_counters(const Counters& c, std::map<std::string, double>& s) {
  for (const CounterField& f : kCounterFields) s[f.key] = c.*f.member;
}
template <class Get>
Counters counters_from(const Get& get) {
  Counters c;
  for (const CounterField& f : kCounterFields) c.*f.member = get(f.key);
  return c;
}

constexpr bool is_amount(double Counters::*m) {
  for (const CounterField& f : kCounterFields)
    if (f.member == m) return f.amount;
  return false;
}

// A report's number and the counter it adds to.
template <class R>
struct Feed {
  double R::*from;
  double Counters::*into;
};
inline constexpr Feed<FloorReport> kFloorFeeds[] = {
    {&FloorReport::nu_floor_cells, &Counters::nu_floor_cells}, {&FloorReport::mass_added, &Counters::mass_added},
    {&FloorReport::T_floor_cells, &Counters::T_floor_cells},   {&FloorReport::energy_added, &Counters::energy_added},
    {&FloorReport::cap_cells, &Counters::cap_cells},
};
inline constexpr Feed<Rkl2StageReport> kStageFeeds[] = {
    {&Rkl2StageReport::T_floor_cells, &Counters::T_floor_cells},
    {&Rkl2StageReport::energy_added, &Counters::energy_added},
};
// The report's amounts with `weight` (what the rest of the step gives the state they entered),
// its counts as they are.
template <class R, std::size_t N>
void feed(Counters& c, const R& r, const Feed<R> (&feeds)[N], double weight) {
  for (const Feed<R>& f : feeds) c.*f.into += is_amount(f.into) ? weight * (r.*f.from) : r.*f.from;
}

// Summed over the ranks (every rank stops on a bad cell anywhere, and counts every floor).
inline constexpr Named<FloorReport> kFloorReportSums[] = {
    {"bad_cells", member<&FloorReport::bad_cells>},       {"nu_floor_cells", member<&FloorReport::nu_floor_cells>},
    {"mass_added", member<&FloorReport::mass_added>},     {"T_floor_cells", member<&FloorReport::T_floor_cells>},
    {"energy_added", member<&FloorReport::energy_added>}, {"cap_cells", member<&FloorReport::cap_cells>},
};
inline constexpr Named<Rkl2StageReport> kStageReportSums[] = {
    {"inadmissible", member<&Rkl2StageReport::inadmissible>},
    {"T_floor_cells", member<&Rkl2StageReport::T_floor_cells>},
    {"energy_added", member<&Rkl2StageReport::energy_added>},
};
inline constexpr Named<WallForces> kWallForceSums[] = {
    {"plate", member<&WallForces::plate>},
    {"ceiling", member<&WallForces::ceiling>},
};
// Also history.csv's columns, with their digits: mass and energy exactly (conserved, checked to
// round-off), the others with 9.
inline constexpr Named<Totals> kTotalsSums[] = {
    {"mass", member<&Totals::mass>, 17},
    {"momentum_x", element<&Totals::momentum, 0>, 9},
    {"momentum_y", element<&Totals::momentum, 1>, 9},
    {"momentum_z", element<&Totals::momentum, 2>, 9},
    {"energy", member<&Totals::energy>, 17},
    {"kinetic", member<&Totals::kinetic>, 9},
};
// Minima and maxima, exact, so dt is the serial run's. The positivity limit is not among them: it
// is taken from the maxima of the rates (timestep.hpp says why).
inline constexpr Named<StepLimits> kStepLimitMinima[] = {
    {"acoustic", member<&StepLimits::acoustic>},
    {"viscous", member<&StepLimits::viscous>},
    {"thermal", member<&StepLimits::thermal>},
    {"cooling", member<&StepLimits::cooling>},
};
inline constexpr Named<StepLimits> kStepRateMaxima[] = {
    {"rate_x", element<&StepLimits::rate, 0>},
    {"rate_y", element<&StepLimits::rate, 1>},
    {"rate_z", element<&StepLimits::rate, 2>},
};

// A member added to a struct and not to its list fails the build here (every member a double).
static_assert(sizeof(Counters) == std::size(kCounterFields) * sizeof(double), "a Counters member is missing its row");
static_assert(sizeof(FloorReport) == std::size(kFloorReportSums) * sizeof(double), "a FloorReport member unlisted");
static_assert(sizeof(Rkl2StageReport) == std::size(kStageReportSums) * sizeof(double),
              "an Rkl2StageReport member unlisted");
static_assert(sizeof(WallForces) == std::size(kWallForceSums) * sizeof(double), "a WallForces member unlisted");
static_assert(sizeof(Totals) == std::size(kTotalsSums) * sizeof(double), "a Totals member unlisted");
static_assert(sizeof(StepLimits) == (std::size(kStepLimitMinima) + std::size(kStepRateMaxima) + 1) * sizeof(double),
              "a StepLimits member unlisted (positivity, the +1, is taken from the rates)");

}  // namespace granhydro
