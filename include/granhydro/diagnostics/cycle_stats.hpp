#pragma once
// Per-cycle statistics of a driven run, accumulated from every step (host, plain numbers): the
// steps and mean dt, BD11 §IV's measures (Ma_max, the maximum over every step of the cycle of the
// 1%-mass Mach number, not a sample at history lines; the time averages over the cycle of the
// 1%-mass |dp/dz| and |dp/dx| and of the mean |u_x|), the plate force and the take-off and landing
// phases, the RKL2 stages, and which limit bound the steps.
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <map>
#include <string>

#include "granhydro/diagnostics/step_bound.hpp"
#include "granhydro/diagnostics/step_diagnostics.hpp"

namespace granhydro {

// A Ma_max whose selected mass lies at least this much in the plate's row of cells was set by a
// wall cell: the run summary says so.
constexpr double kWallSetShare = 0.5;

struct CycleRow {
  long cycle = 0;  // 0 for the first cycle, [cycle, cycle + 1) periods
  long steps = 0;
  double dt_sum = 0;  // mean dt = dt_sum / steps
  double ma_max = 0;  // max over the cycle's steps of the 1%-mass Mach number
  // The same over the steps in contact with the plate only (the plate force above kContactForce):
  // BD11's "Mach number of the layer with respect to the plate during collision". At Delta = sigma
  // the all-steps maximum is often set in flight by the thin, cold cell the departing layer leaves
  // next to the plate (docs/validation.md), which this one excludes.
  double ma_max_contact = -1;  // -1: no step of the cycle was in contact
  // The plate row's share of the selected mass at the step that set each maximum (StepDiagnostics'
  // ma_1pct_wall_share): above kWallSetShare, one wall cell set it, not the layer.
  double ma_max_wall_share = 0;
  double ma_max_contact_wall_share = 0;
  // Time integrals over the cycle, sum of dt x the value after the step; / dt_sum for the mean.
  double dpdz_dt = 0;                    // of the 1%-mass |dp/dz| (BD11's <|dp/dz|_max>)
  double dpdx_dt = 0;                    // of the 1%-mass |dp/dx| (BD11's <|dp/dx|_max>)
  double ux_mass_dt = 0;                 // of the mass-weighted mean |u_x| (BD11's <|u_x|>)
  double ux_layer_dt = 0;                // of the mean |u_x| over the layer's cells
  double plate_force_max = 0;            // largest plate force of a step, in units of the layer's weight m g
  double takeoff_phase = -1;             // ft of the first contact -> flight transition in the cycle, -1 none
  double landing_phase = -1;             // ft of the first flight -> contact transition in the cycle, -1 none
  double fallback_cells = 0;             // positivity-fallback cell updates during the cycle
  double sts_stages = 0;                 // RKL2 stages summed over the steps (mean = sts_stages / steps)
  double bound_steps[kStepBounds] = {};  // steps each limit bound (StepBound order)

  // The time mean over the cycle of one of the integrals above.
  double time_mean(double integral) const { return dt_sum > 0 ? integral / dt_sum : 0.0; }
};

// How cycles.csv writes a row's number: as it is, per step (the mean over the cycle's steps), or
// per unit time (the time mean over the cycle, CycleRow::time_mean).
enum class CycleMean { none, per_step, per_time };

// One number of a cycle row: its checkpoint key (the `cycle_*` scalar of the cycle in progress;
// none for fallback_cells, which a checkpoint carries as the run's count at the cycle's start),
// its cycles.csv column, written as `mean` with `digits` (0: a count), and its member, a long or
// a double. The steps each limit bound (bound_steps, an array) follow the list, as bound_<limit>.
struct CycleRowField {
  const char* key;
  const char* column;
  CycleMean mean;
  int digits;
  long CycleRow::*whole;
  double CycleRow::*real;

  double of(const CycleRow& r) const { return whole ? double(r.*whole) : r.*real; }
  void set(CycleRow& r, double v) const {
    if (whole)
      r.*whole = long(v);
    else
      r.*real = v;
  }
  // The value of its cycles.csv column.
  double written(const CycleRow& r) const {
    const double v = of(r);
    if (mean == CycleMean::per_step) return v / (r.steps > 0 ? double(r.steps) : 1.0);
    return mean == CycleMean::per_time ? r.time_mean(v) : v;
  }
};
constexpr CycleRowField cycle_field(const char* key, const char* column, long CycleRow::*m) {
  return {key, column, CycleMean::none, 0, m, nullptr};
}
constexpr CycleRowField cycle_field(const char* key, const char* column, double CycleRow::*m, CycleMean mean,
                                    int digits) {
  return {key, column, mean, digits, nullptr, m};
}

// A cycle row's numbers, once, in cycles.csv's order: they drive its columns (driver/campaign_logs.cpp)
// and the checkpoint of the cycle in progress (CycleStats::save and restore). A key is never renamed:
// older checkpoints are read by it.
inline constexpr CycleRowField kCycleRowFields[] = {
    cycle_field("cycle_index", "cycle", &CycleRow::cycle),
    cycle_field("cycle_steps", "steps", &CycleRow::steps),
    cycle_field("cycle_dt_sum", "dt_mean", &CycleRow::dt_sum, CycleMean::per_step, 9),
    cycle_field("cycle_ma_max", "ma_max_1pct", &CycleRow::ma_max, CycleMean::none, 6),
    cycle_field("cycle_ma_max_contact", "ma_max_contact", &CycleRow::ma_max_contact, CycleMean::none, 6),
    cycle_field("cycle_ma_max_wall_share", "ma_max_wall_share", &CycleRow::ma_max_wall_share, CycleMean::none, 4),
    cycle_field("cycle_ma_max_contact_wall_share", "ma_max_contact_wall_share", &CycleRow::ma_max_contact_wall_share,
                CycleMean::none, 4),
    cycle_field("cycle_dpdz_dt", "dpdz_1pct_mean", &CycleRow::dpdz_dt, CycleMean::per_time, 9),
    cycle_field("cycle_dpdx_dt", "dpdx_1pct_mean", &CycleRow::dpdx_dt, CycleMean::per_time, 9),
    cycle_field("cycle_ux_mass_dt", "ux_mass_mean", &CycleRow::ux_mass_dt, CycleMean::per_time, 9),
    cycle_field("cycle_ux_layer_dt", "ux_layer_mean", &CycleRow::ux_layer_dt, CycleMean::per_time, 9),
    cycle_field("cycle_plate_force_max", "plate_force_max", &CycleRow::plate_force_max, CycleMean::none, 6),
    cycle_field("cycle_takeoff", "takeoff_phase", &CycleRow::takeoff_phase, CycleMean::none, 6),
    cycle_field("cycle_landing", "landing_phase", &CycleRow::landing_phase, CycleMean::none, 6),
    cycle_field(nullptr, "fallback_cells", &CycleRow::fallback_cells, CycleMean::none, 0),
    cycle_field("cycle_sts_stages", "sts_stages_mean", &CycleRow::sts_stages, CycleMean::per_step, 4),
};

// The checkpoint key and the cycles.csv column of the steps bound by limit b.
inline std::string cycle_bound_key(int b) { return std::string("cycle_bound_") + step_bound_name(StepBound(b)); }
inline std::string cycle_bound_column(int b) { return std::string("bound_") + step_bound_name(StepBound(b)); }

// A member added to CycleRow and not to the list fails the build here.
constexpr std::size_t kCycleRowWholes = 2;  // cycle, steps: the long members
static_assert(sizeof(CycleRow) == kCycleRowWholes * sizeof(long) +
                                      (std::size(kCycleRowFields) - kCycleRowWholes + kStepBounds) * sizeof(double),
              "a CycleRow member is missing its row in kCycleRowFields");

// In contact while the plate pushes with more than this fraction of the layer's weight m g: the
// dilute gas under a flying layer presses far less.
constexpr double kContactForce = 0.01;

class CycleStats {
 public:
  CycleStats() = default;
  CycleStats(double period, double weight) : period_(period), weight_(weight) {}

  // After every step: the time it ended at, its dt, its diagnostics (the layer statistics of the
  // state after it, the plate force over it), the run's running fallback count, its RKL2 stages
  // and what bound it. Returns true when the step completed a cycle; the completed row is then in
  // `done()`.
  bool add(double t, double dt, const StepDiagnostics& d, double fallback_total, int stages = 0,
           StepBound bound = StepBound::acoustic) {
    bool completed = false;
    const double c = t / period_;
    const long idx = long(std::floor(c - 1e-9));  // a step ending on a boundary belongs to the cycle it closes
    if (idx > row_.cycle) {
      if (row_.steps > 0) completed = close(fallback_prev_);
      row_ = CycleRow{};
      row_.cycle = idx;
      fallback_start_ = fallback_prev_;
    }
    const double phase = c - std::floor(c);
    const double f = weight_ > 0 ? d.plate_force / weight_ : 0.0;
    const bool contact = f > kContactForce;
    if (contact_known_ && contact != contact_) {
      if (!contact && row_.takeoff_phase < 0) row_.takeoff_phase = phase;
      if (contact && row_.landing_phase < 0) row_.landing_phase = phase;
    }
    contact_ = contact;
    contact_known_ = true;
    ++row_.steps;
    row_.dt_sum += dt;
    if (row_.steps == 1 || d.ma_1pct > row_.ma_max) {
      row_.ma_max = d.ma_1pct;
      row_.ma_max_wall_share = d.ma_1pct_wall_share;
    }
    if (contact && d.ma_1pct > row_.ma_max_contact) {
      row_.ma_max_contact = d.ma_1pct;
      row_.ma_max_contact_wall_share = d.ma_1pct_wall_share;
    }
    // A time average: each step's value after it stands for the whole step (BD11 averages "over
    // all times in the cycle"; the steps' dt vary through a cycle, so each counts for its dt).
    row_.dpdz_dt += dt * d.dpdz_1pct;
    row_.dpdx_dt += dt * d.dpdx_1pct;
    row_.ux_mass_dt += dt * d.ux_mass;
    row_.ux_layer_dt += dt * d.ux_layer;
    row_.plate_force_max = std::fmax(row_.plate_force_max, f);
    row_.sts_stages += stages;
    if (int(bound) >= 0 && int(bound) < kStepBounds) row_.bound_steps[int(bound)] += 1;
    fallback_prev_ = fallback_total;
    if (c >= double(row_.cycle + 1) - 1e-9) {  // landed on the cycle's end: close it now
      completed = close(fallback_total);
      row_ = CycleRow{};
      row_.cycle = idx + 1;
      fallback_start_ = fallback_total;
    }
    return completed;
  }
  const CycleRow& done() const { return done_; }
  const CycleRow& current() const { return row_; }
  double weight() const { return weight_; }

  // For checkpoints: the state of the cycle in progress, as named numbers (the `cycle_*` scalars
  // of a checkpoint), and back. A name missing from an older checkpoint reads as 0.
  void save(std::map<std::string, double>& s) const {
    s["layer_weight"] = weight_;
    for (const CycleRowField& f : kCycleRowFields)
      if (f.key) s[f.key] = f.of(row_);
    for (int b = 0; b < kStepBounds; ++b) s[cycle_bound_key(b)] = row_.bound_steps[b];
    // The cycle's own state beside its row.
    s["cycle_fallback_start"] = fallback_start_;
    s["cycle_contact"] = contact_ ? 1.0 : 0.0;
    s["cycle_contact_known"] = contact_known_ ? 1.0 : 0.0;
  }
  void restore(const std::function<double(const std::string&)>& get, double fallback_total) {
    row_ = CycleRow{};
    for (const CycleRowField& f : kCycleRowFields)
      if (f.key) f.set(row_, get(f.key));
    for (int b = 0; b < kStepBounds; ++b) row_.bound_steps[b] = get(cycle_bound_key(b));
    fallback_start_ = get("cycle_fallback_start");
    fallback_prev_ = fallback_total;
    contact_ = get("cycle_contact") != 0;
    contact_known_ = get("cycle_contact_known") != 0;
  }

 private:
  bool close(double fallback_total) {
    done_ = row_;
    done_.fallback_cells = fallback_total - fallback_start_;
    return true;
  }
  double period_ = 1, weight_ = 1;
  CycleRow row_, done_;
  double fallback_start_ = 0, fallback_prev_ = 0;
  bool contact_ = false, contact_known_ = false;
};

}  // namespace granhydro
