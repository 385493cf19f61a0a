#pragma once
// Per-cycle statistics of a driven run, accumulated from every step (host, plain numbers): the
// steps and mean dt, the 1%-mass Mach number's maximum over every step of the cycle (BD11's
// Ma_max, not a sample at history lines), the plate force and the take-off and landing phases,
// the RKL2 stages, and which limit bound the steps.
#include <cmath>

#include "granhydro/diagnostics/step_bound.hpp"

namespace granhydro {

struct CycleRow {
  long cycle = 0;             // 0 for the first cycle, [cycle, cycle + 1) periods
  long steps = 0;
  double dt_sum = 0;          // mean dt = dt_sum / steps
  double ma_max = 0;          // max over the cycle's steps of the 1%-mass Mach number
  double plate_force_max = 0; // largest plate force of a step, in units of the layer's weight m g
  double takeoff_phase = -1;  // ft of the first contact -> flight transition in the cycle, -1 none
  double landing_phase = -1;  // ft of the first flight -> contact transition in the cycle, -1 none
  double fallback_cells = 0;  // positivity-fallback cell updates during the cycle
  double sts_stages = 0;      // RKL2 stages summed over the steps (mean = sts_stages / steps)
  double bound_steps[kStepBounds] = {};  // steps each limit bound (StepBound order)
};

// In contact while the plate pushes with more than this fraction of the layer's weight m g: the
// dilute gas under a flying layer presses far less.
constexpr double kContactForce = 0.01;

class CycleStats {
 public:
  CycleStats() = default;
  CycleStats(double period, double weight) : period_(period), weight_(weight) {}

  // After every step: the time it ended at, its dt, the 1%-mass Ma after it, the plate force over
  // it, the run's running fallback count, its RKL2 stages and what bound it. Returns true when the
  // step completed a cycle; the completed row is then in `done()`.
  bool add(double t, double dt, double ma, double plate_force, double fallback_total, int stages = 0,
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
    const double f = weight_ > 0 ? plate_force / weight_ : 0.0;
    const bool contact = f > kContactForce;
    if (contact_known_ && contact != contact_) {
      if (!contact && row_.takeoff_phase < 0) row_.takeoff_phase = phase;
      if (contact && row_.landing_phase < 0) row_.landing_phase = phase;
    }
    contact_ = contact;
    contact_known_ = true;
    ++row_.steps;
    row_.dt_sum += dt;
    row_.ma_max = std::fmax(row_.ma_max, ma);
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

  // For checkpoints: the state of the cycle in progress, as numbers, and back.
  struct State {
    double cycle, steps, dt_sum, ma_max, plate_force_max, takeoff, landing, fallback_start, contact, contact_known;
    double sts_stages = 0;
    double bound_steps[kStepBounds] = {};
  };
  State state() const {
    State s{double(row_.cycle), double(row_.steps), row_.dt_sum, row_.ma_max, row_.plate_force_max,
            row_.takeoff_phase, row_.landing_phase, fallback_start_, contact_ ? 1.0 : 0.0,
            contact_known_ ? 1.0 : 0.0};
    s.sts_stages = row_.sts_stages;
    for (int b = 0; b < kStepBounds; ++b) s.bound_steps[b] = row_.bound_steps[b];
    return s;
  }
  void restore(const State& s, double fallback_total) {
    row_ = CycleRow{};
    row_.cycle = long(s.cycle);
    row_.steps = long(s.steps);
    row_.dt_sum = s.dt_sum;
    row_.ma_max = s.ma_max;
    row_.plate_force_max = s.plate_force_max;
    row_.takeoff_phase = s.takeoff;
    row_.landing_phase = s.landing;
    row_.sts_stages = s.sts_stages;
    for (int b = 0; b < kStepBounds; ++b) row_.bound_steps[b] = s.bound_steps[b];
    fallback_start_ = s.fallback_start;
    fallback_prev_ = fallback_total;
    contact_ = s.contact != 0;
    contact_known_ = s.contact_known != 0;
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
