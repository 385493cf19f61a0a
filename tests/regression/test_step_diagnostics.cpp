// BD11 §IV's per-step and per-cycle measures through the real program: a short driven quasi-2D box
// run by `run_program` writes cycles.csv rows that are exactly the maxima and time averages of the
// per-step values one collects by stepping a Simulation with the same config oneself; every column
// of history.csv, cycles.csv and cycles_summary.csv is the one docs/output.md documents, in its
// order, and every value is finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "granhydro/app/run_program.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/diagnostics/cycle_summary.hpp"
#include "granhydro/driver/campaign_logs.hpp"
#include "granhydro/driver/simulation.hpp"

using namespace granhydro;

namespace {

using Table = test::CsvTable;
using test::column;
using test::read_csv;

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// The column names docs/output.md lists for one file: the backquoted names in the first cell of
// each table row after the paragraph that starts with **`file`**, up to the next such paragraph.
std::vector<std::string> documented_columns(const std::string& file) {
  const std::string doc = std::string(__FILE__).substr(0, std::string(__FILE__).rfind("/tests/")) + "/docs/output.md";
  std::ifstream in(doc);
  EXPECT_TRUE(in.good()) << doc;
  std::vector<std::string> names;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("**", 0) == 0 || line.rfind("#", 0) == 0) inside = line.rfind("**`" + file + "`", 0) == 0;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (size_t a = first.find('`'); a != std::string::npos;) {
      const size_t b = first.find('`', a + 1);
      if (b == std::string::npos) break;
      names.push_back(first.substr(a + 1, b - a - 1));
      a = first.find('`', b + 1);
    }
  }
  return names;
}

// A quasi-2D box of 24 x 32 cells at Delta = sigma, BD11's drive. (Short: under the debug preset's
// sanitizers a cycle takes half a minute.)
std::string write_config(const std::string& root, const std::string& out, int history_steps, double cycles) {
  const std::string path = root + "/q2d.toml";
  std::ofstream(path) << "[grid]\nnx = 24\nny = 1\nnz = 32\nLx = 24\nLy = 1\nLz = 32\n"
                         "[init]\nperturbation = 0.02\nseed = 5\n[run]\ncycles = "
                      << cycles << "\n[output]\ndir = \"" << out << "\"\nhistory_steps = " << history_steps
                      << "\ncheckpoint_cycles = 0\n";
  return path;
}

struct StepRecord {
  double t, dt;
  StepDiagnostics d;
};

}  // namespace

TEST(StepDiagnostics, CycleRowsAreTheMaximaAndTimeMeansOfEveryStep) {
  char tmpl[] = "/tmp/granhydro_stepdiag_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  const std::string config = write_config(root, root + "/run", 1, 2);
  RunOptions o;
  o.config_path = config;
  o.quiet = true;
  ASSERT_EQ(run_program(o), 0);
  const Table cycles = read_csv(root + "/run/cycles.csv");
  ASSERT_EQ(cycles.size(), 3u) << "a header and two cycles";

  // the same config, stepped here as the campaign steps it (towards the end time, no events)
  const SimConfig cfg = parse_config_file(config);
  Simulation sim(cfg);
  sim.set_per_step_diagnostics(true);
  const double period = sim.plate().period(), t_end = cfg.run.cycles * period;
  const double weight = sim.totals().mass * cfg.drive.g;
  std::vector<StepRecord> steps;
  while (sim.time() < t_end) {
    sim.step_towards(t_end);
    ASSERT_EQ(sim.diagnostics().state_step, sim.steps());
    steps.push_back({sim.time(), sim.last_dt_taken(), sim.diagnostics()});
  }
  const std::vector<std::string>& h = cycles[0];
  CycleSummary summary(cfg.output.summary_cycles);
  for (int c = 0; c < 2; ++c) {
    CycleRow mine;
    mine.cycle = c;
    for (const StepRecord& s : steps) {
      const double cyc = s.t / period;
      if (!(cyc > c + 1e-9 && cyc <= c + 1 + 1e-9)) continue;
      ++mine.steps;
      mine.dt_sum += s.dt;
      if (s.d.ma_1pct > mine.ma_max) {
        mine.ma_max = s.d.ma_1pct;
        mine.ma_max_wall_share = s.d.ma_1pct_wall_share;
      }
      if (s.d.plate_force / weight > kContactForce && s.d.ma_1pct > mine.ma_max_contact) {
        mine.ma_max_contact = s.d.ma_1pct;
        mine.ma_max_contact_wall_share = s.d.ma_1pct_wall_share;
      }
      mine.dpdz_dt += s.dt * s.d.dpdz_1pct;
      mine.dpdx_dt += s.dt * s.d.dpdx_1pct;
      mine.ux_mass_dt += s.dt * s.d.ux_mass;
      mine.ux_layer_dt += s.dt * s.d.ux_layer;
    }
    const std::vector<std::string>& row = cycles[c + 1];
    EXPECT_EQ(long(number(row[column(h, "steps")])), mine.steps) << "cycle " << c;
    // The wall shares of the steps that set the maxima (4 digits in cycles.csv).
    EXPECT_NEAR(number(row[column(h, "ma_max_wall_share")]), mine.ma_max_wall_share, 1e-4) << "cycle " << c;
    EXPECT_NEAR(number(row[column(h, "ma_max_contact_wall_share")]), mine.ma_max_contact_wall_share, 1e-4)
        << "cycle " << c;
    const struct {
      const char* name;
      double mine;
      double rel;  // the digits cycles.csv writes
    } expect[] = {{"ma_max_1pct", mine.ma_max, 1e-5},
                  {"ma_max_contact", mine.ma_max_contact, 1e-5},
                  {"dpdz_1pct_mean", mine.time_mean(mine.dpdz_dt), 1e-8},
                  {"dpdx_1pct_mean", mine.time_mean(mine.dpdx_dt), 1e-8},
                  {"ux_mass_mean", mine.time_mean(mine.ux_mass_dt), 1e-8},
                  {"ux_layer_mean", mine.time_mean(mine.ux_layer_dt), 1e-8},
                  {"dt_mean", mine.dt_sum / double(mine.steps), 1e-8}};
    for (const auto& e : expect) {
      EXPECT_GT(e.mine, 0.0) << e.name << ", cycle " << c;
      EXPECT_NEAR(number(row[column(h, e.name)]), e.mine, e.rel * e.mine) << e.name << ", cycle " << c;
    }
    summary.add(mine);
  }
  // the last-N summary of those rows
  const Table sum = read_csv(root + "/run/cycles_summary.csv");
  ASSERT_EQ(sum.size(), size_t(1 + kSummaryQuantities));
  const std::vector<SummaryLine> lines = summary.lines();
  for (int q = 0; q < kSummaryQuantities; ++q) {
    const auto& r = sum[q + 1];
    EXPECT_EQ(r[0], lines[q].quantity);
    if (r[0] == "plate_force_max" || r[0] == "takeoff_phase" || r[0] == "landing_phase") continue;  // not collected
    EXPECT_NEAR(number(r[1]), lines[q].mean, 1e-5 * std::fabs(lines[q].mean)) << r[0];
    EXPECT_NEAR(number(r[2]), lines[q].sd, 1e-5 * std::fabs(lines[q].mean)) << r[0];
    EXPECT_EQ(number(r[3]), 2.0) << r[0];
  }
  // the history rows (every step) hold the same per-step values
  const Table hist = read_csv(root + "/run/history.csv");
  ASSERT_EQ(hist.size(), steps.size() + 2) << "a header, the initial state and every step";
  const int hm = column(hist[0], "ma_1pct"), hz = column(hist[0], "dpdz_1pct"), hc = column(hist[0], "z_cm");
  for (size_t s = 0; s < steps.size(); s += 97) {
    EXPECT_NEAR(number(hist[s + 2][hm]), steps[s].d.ma_1pct, 1e-5 * steps[s].d.ma_1pct) << "step " << s + 1;
    EXPECT_NEAR(number(hist[s + 2][hz]), steps[s].d.dpdz_1pct, 1e-8 * steps[s].d.dpdz_1pct) << "step " << s + 1;
    EXPECT_NEAR(number(hist[s + 2][hc]), steps[s].d.z_cm, 1e-8 * steps[s].d.z_cm) << "step " << s + 1;
  }
}

TEST(StepDiagnostics, EveryColumnIsDocumentedAndEveryValueFinite) {
  char tmpl[] = "/tmp/granhydro_stepdiag_cols_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  RunOptions o;
  o.config_path = write_config(root, root + "/run", 50, 1.5);
  o.quiet = true;
  ASSERT_EQ(run_program(o), 0);
  const struct {
    const char* file;
    std::vector<std::string> columns;
  } files[] = {
      {"history.csv", history_columns()}, {"cycles.csv", cycle_columns()}, {"cycles_summary.csv", summary_columns()}};
  for (const auto& f : files) {
    const Table t = read_csv(root + "/run/" + f.file);
    ASSERT_GE(t.size(), 2u) << f.file;
    EXPECT_EQ(t[0], f.columns) << f.file << ": the header is the program's column list";
    EXPECT_EQ(documented_columns(f.file), f.columns) << f.file << ": docs/output.md lists other columns";
    for (size_t r = 1; r < t.size(); ++r) {
      ASSERT_EQ(t[r].size(), t[0].size()) << f.file << " row " << r;
      for (size_t c = 0; c < t[r].size(); ++c) {
        const std::string& name = t[0][c];
        if (name == "dt_bound" || name == "quantity") continue;  // words
        char* end = nullptr;
        const double v = std::strtod(t[r][c].c_str(), &end);
        EXPECT_TRUE(*end == '\0' && end != t[r][c].c_str() && std::isfinite(v))
            << f.file << " row " << r << " " << name << " = " << t[r][c];
      }
    }
  }
  // the layer statistics of a driven layer are all of them positive once it moves
  const Table hist = read_csv(root + "/run/history.csv");
  for (const char* name : {"ma_1pct", "dpdz_1pct", "dpdx_1pct", "ux_mass_mean", "ux_layer_mean", "z_cm"})
    EXPECT_GT(number(hist.back()[column(hist[0], name)]), 0.0) << name;
}

// walls.viscous_pull (the sensitivity study of docs/validation.md): by default the wall only
// pushes, so the plate force over a cycle never falls below zero (beyond the round-off of the
// RK stages' combination); with the rule off, the viscous normal stress pulls on the departing
// layer and the plate force goes clearly negative.
TEST(StepDiagnostics, ThePlatePullsOnTheLayerOnlyWithViscousPull) {
  char tmpl[] = "/tmp/granhydro_pull_XXXXXX";
  const std::string root = mkdtemp(tmpl);
  const std::string config = write_config(root, root + "/run", 100, 1);
  double least[2] = {0, 0};
  for (int pull = 0; pull < 2; ++pull) {
    const SimConfig cfg = parse_config_file(config, {pull ? "walls.viscous_pull=true" : "walls.viscous_pull=false"});
    Simulation sim(cfg);
    const double weight = sim.totals().mass * cfg.drive.g, t_end = sim.plate().period();
    while (sim.time() < t_end) {
      sim.step_towards(t_end);
      least[pull] = std::fmin(least[pull], sim.diagnostics().plate_force / weight);
    }
  }
  EXPECT_GT(least[0], -1e-2) << "the wall pulled although walls.viscous_pull = false";
  EXPECT_LT(least[1], -5e-2) << "walls.viscous_pull = true did not let the wall pull";
}
