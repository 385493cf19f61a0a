// The campaign's schedule (driver/schedule.hpp).
#include "granhydro/driver/schedule.hpp"

#include <algorithm>

namespace granhydro {

TimedOutput::TimedOutput(double every, double period, Rounding rounding, double from, double to)
    : every_(every), period_(period), from_(from), to_(to), tol_(1e-9 * std::max(period, 1.0)), rounding_(rounding) {}

double TimedOutput::plan(double t) {
  if (!(every_ > 0)) return next_ = kNever;
  const double interval = every_ * period_;
  // The first m whose time is after t; a t on an event's time (up to round-off) is past it.
  long m = long(std::floor(t / interval * (1 + 1e-12))) + 1;
  if (m * every_ < from_) m = long(std::ceil(from_ / every_ - 1e-9));
  if (!(m * every_ < to_)) return next_ = kNever;
  next_ = rounding_ == Rounding::interval_first ? m * interval : m * every_ * period_;
  return next_;
}

Schedule::Schedule(const OutputConfig& o, double period, double t_end)
    : step_snapshot_{o.snapshot_steps},
      history_{o.history_steps},
      phased_(o.snapshot_phase > 0 && period > 0),
      snapshot_from_(o.snapshot_from),
      t_end_(t_end),
      progress_s_(o.progress_s),
      wall_limit_s_(o.wall_limit_s) {
  if (phased_)
    phased_snapshot_ =
        TimedOutput(o.snapshot_phase, period, TimedOutput::Rounding::interval_first, o.snapshot_from, o.snapshot_to);
  if (o.checkpoint_cycles > 0 && period > 0)
    timed_checkpoint_ = TimedOutput(o.checkpoint_cycles, period, TimedOutput::Rounding::cycles_first);
}

double Schedule::plan(double t) {
  return std::fmin(t_end_, std::fmin(phased_snapshot_.plan(t), timed_checkpoint_.plan(t)));
}

bool Schedule::progress_due(double wall) {
  if (wall - last_progress_ < progress_s_) return false;
  last_progress_ = wall;
  return true;
}

}  // namespace granhydro
