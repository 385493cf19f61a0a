// cycles.csv: BD11's Ma_max is the maximum over *every* step of a cycle of the 1%-mass Mach number,
// so it must not depend on how often history lines are written (before the fix it was sampled only
// on history lines, every 100-1000 steps, while it changes several-fold within 0.1 cycle).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "granhydro/app/run_program.hpp"

using namespace granhydro;

namespace {

using test::column;
using test::read_csv;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_column(const std::string& dir, int history_steps, double cycles = 3, const std::string& restart = "",
               long max_steps = 0) {
  char tmpl[] = "/tmp/granhydro_cycles_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  std::ofstream(root + "/c.toml") << "[grid]\nnx = 1\nny = 1\nnz = 40\nLx = 1\nLy = 1\nLz = 40\n"
                                     "[drive]\nGamma = 3.0\n[run]\ncycles = "
                                  << cycles << "\n[output]\ndir = \"" << dir << "\"\nhistory_steps = " << history_steps
                                  << "\ncheckpoint_cycles = 0\n";
  RunOptions o;
  o.config_path = root + "/c.toml";
  o.overrides = {"run.max_steps=" + std::to_string(max_steps)};
  if (!restart.empty()) {
    o.config_path.clear();
    o.restart_path = restart;
  }
  o.overwrite = true;
  o.quiet = true;
  return run_program(o);
}

}  // namespace

TEST(Cycles, MaMaxIsOverEveryStepAndIndependentOfTheHistoryInterval) {
  char tmpl[] = "/tmp/granhydro_cycles_out_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  ASSERT_EQ(run_column(root + "/every", 1), 0);
  ASSERT_EQ(run_column(root + "/sparse", 1000), 0);
  const auto every = read_csv(root + "/every/cycles.csv"), sparse = read_csv(root + "/sparse/cycles.csv");
  ASSERT_EQ(every.size(), 4u) << "a header and three cycles";
  ASSERT_EQ(every, sparse) << "cycles.csv depends on output.history_steps";
  // ... and equals the maximum of the per-step values the history file holds at every step
  const auto h = read_csv(root + "/every/history.csv");
  const int ic = column(h[0], "cycle"), im = column(h[0], "ma_1pct");
  const int cm = column(every[0], "ma_max_1pct"), cs = column(every[0], "steps");
  for (int c = 0; c < 3; ++c) {
    double m = 0;
    long steps = 0;
    for (size_t r = 2; r < h.size(); ++r) {  // row 1 is the initial state, before any step
      const double cyc = std::atof(h[r][ic].c_str());
      if (cyc > c && cyc <= c + 1 + 1e-9) {
        m = std::max(m, std::atof(h[r][im].c_str()));
        ++steps;
      }
    }
    EXPECT_NEAR(std::atof(every[c + 1][cm].c_str()), m, 1e-5 * m) << "cycle " << c;
    EXPECT_EQ(std::atol(every[c + 1][cs].c_str()), steps) << "cycle " << c;
  }
  // the sparse history's own maximum column covers every step since its previous line
  const auto hs = read_csv(root + "/sparse/history.csv");
  const int jm = column(hs[0], "ma_max_1pct");
  double sparse_max = 0;
  for (size_t r = 1; r < hs.size(); ++r) sparse_max = std::max(sparse_max, std::atof(hs[r][jm].c_str()));
  double all = 0;
  for (size_t r = 1; r < every.size(); ++r) all = std::max(all, std::atof(every[r][cm].c_str()));
  EXPECT_NEAR(sparse_max, all, 1e-5 * all);
}

// A run stopped in the middle of a cycle and restarted writes the same cycles.csv, cycles_summary.csv
// and history as an uninterrupted one: the cycle in progress (its maxima and time integrals), the
// last N cycles of the summary and the per-step maximum since the last history line travel in the
// checkpoint.
TEST(Cycles, RestartMidCycleContinuesTheCycleRowsBitForBit) {
  char tmpl[] = "/tmp/granhydro_cycles_rs_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  ASSERT_EQ(run_column(root + "/a", 50, 3), 0);
  // stopped by a step count (a stop at an end time would land a shortened step there), mid-cycle 1
  ASSERT_EQ(run_column(root + "/b", 50, 3, "", 400), 0);  // a multiple of history_steps: no extra row
  ASSERT_EQ(run_column(root + "/b", 50, 3, root + "/b/checkpoint.h5", 0), 0);
  EXPECT_EQ(read_all(root + "/a/cycles.csv"), read_all(root + "/b/cycles.csv"));
  EXPECT_EQ(read_all(root + "/a/cycles_summary.csv"), read_all(root + "/b/cycles_summary.csv"));
  EXPECT_EQ(read_all(root + "/a/history.csv"), read_all(root + "/b/history.csv"));
  EXPECT_EQ(read_csv(root + "/a/cycles.csv").size(), 4u);
}
