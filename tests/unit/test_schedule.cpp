// The campaign's schedule (driver/schedule.hpp): when each output is due, within what tolerance,
// with which rounding, and that a schedule made afresh at a restart's time plans what the
// uninterrupted one would have.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "granhydro/driver/schedule.hpp"

using namespace granhydro;

namespace {

OutputConfig outputs() {
  OutputConfig o;
  o.snapshot_phase = 0.25;
  o.checkpoint_cycles = 1.0;
  o.history_steps = 10;
  o.snapshot_steps = 0;
  o.progress_s = 5.0;
  return o;
}

}  // namespace

TEST(Schedule, PhaseSnapshotsLandWithinTheirTolerance) {
  const double period = 2.0;
  TimedOutput snap(0.25, period, TimedOutput::Rounding::interval_first);
  EXPECT_DOUBLE_EQ(snap.plan(0.0), 0.5);
  EXPECT_DOUBLE_EQ(snap.tolerance(), 2e-9);  // 1e-9 of the period
  EXPECT_TRUE(snap.due(0.5));
  EXPECT_TRUE(snap.due(0.5 + 1e-9));
  EXPECT_FALSE(snap.due(0.5 + 1e-8));
  EXPECT_FALSE(snap.due(0.3));
  // a step that ended on the event (up to round-off) plans the next one
  EXPECT_DOUBLE_EQ(snap.plan(0.5), 1.0);
  EXPECT_DOUBLE_EQ(snap.plan(0.5 * (1 - 1e-14)), 1.0);
  EXPECT_DOUBLE_EQ(snap.plan(0.7), 1.0);
}

TEST(Schedule, SnapshotWindowInCycles) {
  TimedOutput snap(0.25, 1.0, TimedOutput::Rounding::interval_first, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(snap.plan(0.0), 1.0);  // the first event in [1, 2) cycles
  EXPECT_DOUBLE_EQ(snap.plan(1.0), 1.25);
  EXPECT_DOUBLE_EQ(snap.plan(1.5), 1.75);
  EXPECT_EQ(snap.plan(1.75), kNever);  // 2 is outside
  EXPECT_FALSE(snap.due(2.0));
}

TEST(Schedule, EachOutputKeepsItsRounding) {
  // m (every T) and (m every) T differ in the last bit for some m: snapshots take the first,
  // checkpoints the second, as they always have (so runs continue bit for bit).
  const double every = 0.1, period = 3.0;
  TimedOutput snap(every, period, TimedOutput::Rounding::interval_first);
  TimedOutput ckpt(every, period, TimedOutput::Rounding::cycles_first);
  int differing = 0;
  for (long m = 1; m <= 200; ++m) {
    const double t = (m - 0.5) * every * period;  // between events m - 1 and m
    EXPECT_EQ(snap.plan(t), m * (every * period)) << m;
    EXPECT_EQ(ckpt.plan(t), m * every * period) << m;
    differing += snap.next() != ckpt.next();
  }
  EXPECT_GT(differing, 0);  // otherwise this test shows nothing
}

TEST(Schedule, StepsToTheNearestOutputOrTheEnd) {
  OutputConfig o = outputs();
  o.checkpoint_cycles = 0.6;
  Schedule s(o, 1.0, 1.1);
  EXPECT_DOUBLE_EQ(s.plan(0.0), 0.25);  // a snapshot first
  EXPECT_EQ(s.snapshots_due(0.25, 7), 1);
  EXPECT_FALSE(s.checkpoint_due(0.25));
  EXPECT_DOUBLE_EQ(s.plan(0.5), 0.6);  // then the checkpoint
  EXPECT_TRUE(s.checkpoint_due(0.6));
  EXPECT_EQ(s.snapshots_due(0.6, 8), 0);
  EXPECT_DOUBLE_EQ(s.plan(1.0), 1.1);  // the end before the next snapshot (1.25)
  // no timed outputs without a period: straight to the end
  Schedule undriven(o, 0.0, 3.0);
  EXPECT_EQ(undriven.plan(1.0), 3.0);
  EXPECT_FALSE(undriven.snapshot_at_start());
}

TEST(Schedule, NoTimedCheckpointAtTheEnd) {
  Schedule s(outputs(), 1.0, 2.0);
  EXPECT_DOUBLE_EQ(s.plan(1.5), 1.75);
  EXPECT_DOUBLE_EQ(s.plan(1.8), 2.0);
  EXPECT_FALSE(s.checkpoint_due(2.0));  // the run writes its last one there anyway
  EXPECT_TRUE(s.snapshots_due(2.0, 3) == 1);
}

TEST(Schedule, StepCountOutputs) {
  OutputConfig o = outputs();
  o.snapshot_steps = 5;
  Schedule s(o, 1.0, 10.0);
  EXPECT_TRUE(s.snapshot_at_start());
  EXPECT_TRUE(s.history_at_start());
  EXPECT_TRUE(s.history_due(20));
  EXPECT_FALSE(s.history_due(25));
  s.plan(0.2);
  EXPECT_EQ(s.snapshots_due(0.25, 10), 2);  // a phase and a step count on one step: two snapshots
  EXPECT_EQ(s.snapshots_due(0.3, 10), 1);
  EXPECT_EQ(s.snapshots_due(0.3, 11), 0);
  EXPECT_TRUE(s.history_at_end(25));
  EXPECT_FALSE(s.history_at_end(30));  // that state's row is written already
  o.history_steps = 0;
  o.snapshot_from = 0.5;
  Schedule quiet(o, 1.0, 10.0);
  EXPECT_FALSE(quiet.history_at_start());
  EXPECT_FALSE(quiet.history_at_end(25));
  EXPECT_FALSE(quiet.snapshot_at_start());  // the window opens later
}

TEST(Schedule, ProgressAndWallLimit) {
  OutputConfig o = outputs();
  o.wall_limit_s = 60;
  Schedule s(o, 1.0, 10.0);
  EXPECT_FALSE(s.progress_due(4.9));
  EXPECT_TRUE(s.progress_due(5.0));
  EXPECT_FALSE(s.progress_due(9.9));  // five seconds from the last line, not from the start
  EXPECT_TRUE(s.progress_due(10.0));
  EXPECT_FALSE(s.wall_limit_reached(59.0));
  EXPECT_TRUE(s.wall_limit_reached(60.0));
  o.wall_limit_s = 0;
  EXPECT_FALSE(Schedule(o, 1.0, 10.0).wall_limit_reached(1e9));
}

TEST(Schedule, ARestartResumesTheNextTime) {
  // The landing times of a run stepped from 0 (steps of 0.07 cut to land on every output), and
  // those of a schedule made afresh at each checkpoint's time, as a restart makes it.
  OutputConfig o = outputs();
  o.snapshot_phase = 0.05;
  o.checkpoint_cycles = 0.3;
  const double period = 1.7, t_end = 4 * period;
  auto landings = [&](double t, Schedule& s, std::vector<double>& out, std::vector<double>* checkpoints) {
    while (t < t_end) {
      const double target = s.plan(t);
      t = t + 0.07 >= target ? target : t + 0.07;
      if (s.snapshots_due(t, 1) > 0 || s.checkpoint_due(t)) out.push_back(t);
      if (checkpoints && s.checkpoint_due(t)) checkpoints->push_back(t);
    }
  };
  Schedule whole(o, period, t_end);
  std::vector<double> all, checkpoints;
  landings(0.0, whole, all, &checkpoints);
  ASSERT_GT(checkpoints.size(), 5u);
  for (double t_ckpt : checkpoints) {
    Schedule resumed(o, period, t_end);
    std::vector<double> rest;
    landings(t_ckpt, resumed, rest, nullptr);
    const std::vector<double> expected(std::find(all.begin(), all.end(), t_ckpt) + 1, all.end());
    EXPECT_EQ(rest, expected) << "restart at t = " << t_ckpt;
  }
}
