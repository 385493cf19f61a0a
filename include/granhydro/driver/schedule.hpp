#pragma once
// When each output of a campaign is due (AthenaK's and Parthenon's output parameters: every output
// owns its next time, its interval and its tolerance). The campaign steps to the next time an
// output needs a step to land on, then writes whatever is due; a restart plans from its
// checkpoint's time and so resumes where the run would have gone on. Cycle rows are not here:
// CycleStats closes a cycle itself, from every step (diagnostics/cycle_stats.hpp). Host code.
#include <cmath>

#include "granhydro/config/run_config.hpp"

namespace granhydro {

constexpr double kNever = 1e300;  // the time of an output that has no next event

// An output at times of the plate's cycle: event m = 1, 2, ... every `every` cycles, those with
// m * every in [from, to) cycles, due when a step ends within its tolerance of the event's time.
class TimedOutput {
 public:
  // How event m's time is formed. The two round differently in the last bit; each output keeps
  // the arithmetic it has always had, so that runs and restarts continue bit for bit.
  enum class Rounding {
    interval_first,  // m x (every T): snapshots
    cycles_first,    // (m x every) x T: checkpoints
  };
  TimedOutput() = default;  // off: never due
  TimedOutput(double every, double period, Rounding rounding, double from = 0, double to = 1e30);

  // The first event after time t (kNever: none), which `due` then asks about.
  double plan(double t);
  double next() const { return next_; }
  // An event that coincides with the step's end up to round-off is due.
  bool due(double t) const { return std::fabs(t - next_) <= tol_; }
  double tolerance() const { return tol_; }

 private:
  double every_ = 0, period_ = 0, from_ = 0, to_ = 1e30, tol_ = 0;
  Rounding rounding_ = Rounding::interval_first;
  double next_ = kNever;
};

// An output every `every` steps (0: never).
struct StepOutput {
  long every = 0;
  bool due(long step) const { return every > 0 && step % every == 0; }
};

class Schedule {
 public:
  // period: the plate's (0 without a drive: no timed outputs); t_end: the run's end.
  Schedule(const OutputConfig& o, double period, double t_end);

  // Before a step from time t: the time it must land on (the end, or the next timed snapshot or
  // checkpoint), and what the *_due below then ask about.
  double plan(double t);

  // At step 0, before the first step: the initial state's snapshot and history row.
  bool snapshot_at_start() const { return phased_ && snapshot_from_ <= 0; }
  bool history_at_start() const { return history_.every > 0; }
  // After a step that ended at time t with step count `step`. A timed snapshot and a step-count
  // one that fall on the same step are two snapshots, as they have always been.
  int snapshots_due(double t, long step) const { return int(phased_snapshot_.due(t)) + int(step_snapshot_.due(step)); }
  bool history_due(long step) const { return history_.due(step); }
  // Not at the end: the run writes its last checkpoint there anyway.
  bool checkpoint_due(double t) const { return t < t_end_ && timed_checkpoint_.due(t); }
  // wall: seconds since the run started; true at most once per progress interval.
  bool progress_due(double wall);
  bool wall_limit_reached(double wall) const { return wall_limit_s_ > 0 && wall >= wall_limit_s_; }
  // At the end: a history row for the last state unless one was just written.
  bool history_at_end(long step) const { return history_.every > 0 && !history_.due(step); }

 private:
  TimedOutput phased_snapshot_, timed_checkpoint_;
  StepOutput step_snapshot_, history_;
  bool phased_ = false;  // snapshots at phases of the cycle
  double snapshot_from_ = 0;
  double t_end_ = 0;
  double progress_s_ = 0, last_progress_ = 0;
  double wall_limit_s_ = 0;
};

}  // namespace granhydro
