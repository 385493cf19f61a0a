// The frequencies of a sweep and each frequency's run configuration (config/sweep_plan.hpp).
#include "granhydro/config/sweep_plan.hpp"

#include <gtest/gtest.h>

#include "granhydro/config/config_file.hpp"

using namespace granhydro;

TEST(SweepPlan, BD11RangeGivesSevenFrequenciesEndsIncluded) {
  const auto p = sweep_points(SweepConfig{});  // 0.2 .. 0.5 step 0.05
  ASSERT_EQ(p.size(), 7u);
  EXPECT_DOUBLE_EQ(p.front().fstar, 0.2);
  EXPECT_NEAR(p.back().fstar, 0.5, 1e-12);
  EXPECT_EQ(p.front().folder, "fstar_0.2000");
  EXPECT_EQ(p[1].folder, "fstar_0.2500");
  EXPECT_EQ(p.back().folder, "fstar_0.5000");
  SweepConfig one;
  one.fstar_min = one.fstar_max = 0.25;
  ASSERT_EQ(sweep_points(one).size(), 1u);
  SweepConfig uneven;  // 0.2, 0.3, 0.4: 0.45 is not reached
  uneven.fstar_max = 0.45;
  uneven.fstar_step = 0.1;
  EXPECT_EQ(sweep_points(uneven).size(), 3u);
}

TEST(SweepPlan, RefusesEmptyHugeAndCollidingLists) {
  SweepConfig s;
  s.fstar_max = 0.1;
  try {
    sweep_points(s);
    ADD_FAILURE() << "fstar_max < fstar_min accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.fstar_max = 0.1 is below sweep.fstar_min = 0.2"), std::string::npos)
        << e.what();
  }
  s = SweepConfig{};
  s.fstar_step = 1e-4;  // 3001 frequencies
  EXPECT_THROW(sweep_points(s), ConfigError);
  s.fstar_max = 0.2005;
  s.fstar_step = 2e-5;  // 26 frequencies, several per folder name
  EXPECT_THROW(sweep_points(s), ConfigError);
  s = SweepConfig{};
  s.pattern_phase = 0.3;  // not on the quarter-cycle snapshot schedule
  EXPECT_THROW(sweep_points(s), ConfigError);
}

TEST(SweepPlan, AFinerStepNamesTheSameFrequencyExactly) {
  SweepConfig coarse, fine;
  fine.fstar_step = 0.01;
  const auto a = sweep_points(coarse), b = sweep_points(fine);
  ASSERT_EQ(b.size(), 31u);
  EXPECT_EQ(a[3].folder, "fstar_0.3500");
  EXPECT_EQ(b[15].folder, "fstar_0.3500");
  EXPECT_EQ(a[3].fstar, b[15].fstar) << "the same folder must hold the same f*, bit for bit";
  EXPECT_EQ(a[3].fstar, 0.35);
}

TEST(SweepPlan, RunConfigOfOneFrequency) {
  SimConfig c;
  c.output.dir = "out/sweep";
  c.sweep.spinup_cycles = 20;
  c.sweep.measured_cycles = 6;
  c.sweep.pattern_phase = 0.5;
  c.output.snapshot_steps = 100;
  const SimConfig r = sweep_run_config(c, {0.35, "fstar_0.3500"});
  EXPECT_EQ(r.drive.fstar, 0.35);
  EXPECT_EQ(r.run.cycles, 26.0);
  EXPECT_EQ(r.output.summary_cycles, 6);
  EXPECT_EQ(r.output.dir, "out/sweep/fstar_0.3500");
  // snapshots every quarter cycle through the measured cycles (20, 20.25, ..., 25.75): those at
  // phase 0.5 are the pattern's; at phase 0, one per cycle
  EXPECT_EQ(r.output.snapshot_phase, 0.25);
  EXPECT_EQ(r.output.snapshot_from, 20.0);
  EXPECT_EQ(r.output.snapshot_to, 26.0);
  EXPECT_EQ(r.output.snapshot_steps, 0);
  EXPECT_EQ(r.run.max_steps, 0);
  EXPECT_NO_THROW(validate(r));
  c.sweep.pattern_phase = 0.0;
  c.run.max_steps = 5;
  const SimConfig r0 = sweep_run_config(c, {0.35, "fstar_0.3500"});
  EXPECT_EQ(r0.output.snapshot_phase, 1.0);
  EXPECT_EQ(r0.run.max_steps, 0) << "a step limit would end the run before its measured cycles";
}
