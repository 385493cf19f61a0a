// The driver's tallies as lists of named numbers (driver/tallies.hpp, and the cycle row's list of
// diagnostics/cycle_stats.hpp): the checkpoint keys and history.csv columns they drive stay what
// files already hold (cycles.csv's columns: StepDiagnostics.EveryColumnIsDocumentedAndEveryValueFinite),
// += and the checkpoint round trip reach every counter, and a report's amounts are weighted where
// its counts are not.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "granhydro/diagnostics/cycle_stats.hpp"
#include "granhydro/driver/campaign_logs.hpp"
#include "granhydro/driver/tallies.hpp"

using namespace granhydro;

namespace {
// Every counter a different value (so a member reached twice, or not at all, shows).
Counters numbered(double base) {
  Counters c;
  double v = base;
  for (const CounterField& f : kCounterFields) c.*f.member = v++;
  return c;
}
}  // namespace

TEST(Tallies, CheckpointKeysAreThoseOfEveryCheckpointWritten) {
  std::map<std::string, double> s;
  save_counters(numbered(1), s);
  const std::map<std::string, double> expected{{"nu_floor_cells", 1}, {"mass_added", 2}, {"energy_added", 3},
                                               {"T_floor_cells", 4},  {"cap_cells", 5},  {"fallback_cells", 6},
                                               {"step_retries", 7}};
  EXPECT_EQ(s, expected);
}

TEST(Tallies, HistoryColumnsAreTheDocumentedOnes) {
  // docs/output.md; a change here breaks every reader of history.csv
  const std::vector<std::string> expected{"step",
                                          "time",
                                          "cycle",
                                          "dt",
                                          "mass",
                                          "momentum_x",
                                          "momentum_y",
                                          "momentum_z",
                                          "energy",
                                          "kinetic",
                                          "ma_1pct",
                                          "ma_max_1pct",
                                          "dpdz_1pct",
                                          "dpdx_1pct",
                                          "ux_mass_mean",
                                          "ux_layer_mean",
                                          "z_cm",
                                          "plate_force",
                                          "nu_floor_cells",
                                          "floor_mass_added",
                                          "floor_energy_added",
                                          "T_floor_cells",
                                          "cap_cells",
                                          "fallback_cells",
                                          "step_retries",
                                          "sts_stages",
                                          "dt_bound"};
  EXPECT_EQ(history_columns(), expected);
}

TEST(Tallies, RoundTripAndSumReachEveryCounter) {
  const Counters a = numbered(1);
  std::map<std::string, double> s;
  save_counters(a, s);
  const Counters back = counters_from([&s](const char* k) { return s.at(k); });
  Counters sum = numbered(10);
  sum += a;
  double expected = 11;  // 10 + 1, 11 + 2, ...
  for (const CounterField& f : kCounterFields) {
    EXPECT_EQ(back.*f.member, a.*f.member) << f.key;
    EXPECT_EQ(sum.*f.member, expected) << f.key;
    expected += 2;
  }
  // an older checkpoint without a key reads it as 0
  const Counters older = counters_from([](const char* k) { return std::string(k) == "cap_cells" ? 0.0 : 1.0; });
  EXPECT_EQ(older.cap_cells, 0.0);
  EXPECT_EQ(older.step_retries, 1.0);
}

TEST(Tallies, ReportsWeighTheirAmountsNotTheirCounts) {
  FloorReport r;
  r.nu_floor_cells = 3;
  r.mass_added = 0.25;
  r.T_floor_cells = 5;
  r.energy_added = 0.75;
  r.cap_cells = 7;
  r.bad_cells = 100;  // not a counter
  Counters c;
  feed(c, r, kFloorFeeds, 0.5);
  EXPECT_EQ(c.nu_floor_cells, 3);
  EXPECT_EQ(c.mass_added, 0.125);
  EXPECT_EQ(c.T_floor_cells, 5);
  EXPECT_EQ(c.energy_added, 0.375);
  EXPECT_EQ(c.cap_cells, 7);
  EXPECT_EQ(c.fallback_cells + c.step_retries, 0);
  Rkl2StageReport st{9, 2, 0.5};
  feed(c, st, kStageFeeds, 0.25);
  EXPECT_EQ(c.T_floor_cells, 7);
  EXPECT_EQ(c.energy_added, 0.5);
}

TEST(Tallies, PackAndUnpackInListOrder) {
  Totals t{1, {2, 3, 4}, 5, 6};
  double v[6];
  EXPECT_EQ(pack(kTotalsSums, t, v), 6);
  for (int q = 0; q < 6; ++q) EXPECT_EQ(v[q], q + 1);
  StepLimits l;
  double w[3] = {7, 8, 9};
  unpack(kStepRateMaxima, l, w);
  EXPECT_EQ(l.rate[0], 7);
  EXPECT_EQ(l.rate[2], 9);
  reduce_over_ranks(kStepLimitMinima, l, &Communicator::min, Communicator());  // one rank: as it was
  EXPECT_EQ(l.acoustic, 1e300);
}

// The cycle in progress through a checkpoint: every key an older checkpoint holds is read, into
// its own place (each key a different value, so a member reached by two keys shows), and written
// back under the same key; no other key is read (`at` throws) or written.
TEST(Tallies, CycleStatsCheckpointKeysAreThoseOfEveryCheckpointWritten) {
  const std::vector<std::string> keys{"cycle_index",
                                      "cycle_steps",
                                      "cycle_dt_sum",
                                      "cycle_ma_max",
                                      "cycle_ma_max_contact",
                                      "cycle_ma_max_wall_share",
                                      "cycle_ma_max_contact_wall_share",
                                      "cycle_dpdz_dt",
                                      "cycle_dpdx_dt",
                                      "cycle_ux_mass_dt",
                                      "cycle_ux_layer_dt",
                                      "cycle_plate_force_max",
                                      "cycle_takeoff",
                                      "cycle_landing",
                                      "cycle_sts_stages",
                                      "cycle_fallback_start",
                                      "cycle_bound_acoustic",
                                      "cycle_bound_positivity",
                                      "cycle_bound_viscous",
                                      "cycle_bound_thermal",
                                      "cycle_bound_cooling",
                                      "cycle_bound_growth",
                                      "cycle_bound_dt_max",
                                      "cycle_bound_output",
                                      "cycle_bound_retry"};
  std::map<std::string, double> given{{"cycle_contact", 1.0}, {"cycle_contact_known", 1.0}};
  double v = 2;
  for (const std::string& k : keys) given[k] = v++;
  CycleStats stats(1.0, 0.5);
  stats.restore([&given](const std::string& k) { return given.at(k); }, 0.0);
  EXPECT_EQ(stats.current().cycle, 2);
  EXPECT_EQ(stats.current().sts_stages, 16);
  std::map<std::string, double> saved;
  stats.save(saved);
  given["layer_weight"] = 0.5;
  EXPECT_EQ(saved, given);
}
