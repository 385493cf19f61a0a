// `granhydro eos-table` tabulates the coefficients the solver uses: the same defaults (the Knudsen
// limiter ell_max = 10 sigma included) and the same keys (a config file, --set overrides). At small
// nu, where the limiter acts, its mu, lambda, kappa, p, c and gamma equal the primitives kernel's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/driver/eos_program.hpp"
#include "granhydro/driver/simulation.hpp"

using namespace granhydro;

namespace {

std::string temp_dir() {
  char tmpl[] = "/tmp/granhydro_eos_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "";
}

// The solver's primitives in a uniform periodic 1-cell box at volume fraction nu, temperature T.
std::map<std::string, double> solver_values(SimConfig c, double nu, double T) {
  c.grid = GridConfig{1, 1, 1, 1.0, 1.0, 1.0, true};
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  c.init.profile = InitProfile::uniform;
  c.init.perturbation = 0.0;
  Simulation sim(c);
  const double n = Granular(c.granular).number_density(nu);
  sim.set_state([n, T](double, double, double) {
    PointState s;
    s.n = n;
    s.T = T;
    return s;
  });
  return {{"p", sim.primitive(PP)[0]},        {"c", sim.primitive(PC)[0]},       {"mu", sim.primitive(PMU)[0]},
          {"lambda", sim.primitive(PLAM)[0]}, {"kappa", sim.primitive(PKAP)[0]}, {"gamma", sim.primitive(PGAM)[0]},
          {"dufour", sim.primitive(PDUF)[0]}};
}

void expect_table_equals_solver(const EosTableOptions& o, const SimConfig& solver_config, const std::string& what) {
  const auto rows = test::read_csv_numbers(o.csv);
  ASSERT_EQ(int(rows.size()), o.rows) << what;
  for (const auto& r : rows) {
    const auto s = solver_values(solver_config, r.at("nu"), o.T);
    for (const auto& kv : s) {
      const double table = r.at(kv.first);
      // the CSV has 10 significant digits
      EXPECT_NEAR(table, kv.second, 2e-9 * std::fabs(kv.second))
          << what << ": " << kv.first << " at nu = " << r.at("nu") << ": eos-table " << table << ", solver "
          << kv.second;
    }
  }
}

}  // namespace

TEST(EosTable, DefaultsAreTheRunsAndSmallNuCoefficientsEqualTheSolvers) {
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  EosTableOptions o;
  o.nu_lo = 1e-4;  // ell = 1178 sigma: the limiter scales mu, lambda, kappa by 0.0085
  o.nu_hi = 1e-2;
  o.rows = 5;
  o.T = 0.7;
  o.csv = dir + "/default.csv";
  ASSERT_EQ(eos_table_program(o), 0);
  const SimConfig defaults;
  ASSERT_GT(defaults.granular.ell_max, 0.0);
  expect_table_equals_solver(o, defaults, "defaults");
  std::remove(o.csv.c_str());
}

TEST(EosTable, GarzoDuftyCoefficientsEqualTheSolvers) {
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  EosTableOptions o;
  o.nu_lo = 1e-3;
  o.nu_hi = 0.6;
  o.rows = 7;
  o.overrides = {"granular.closure=\"garzo_dufty\""};
  o.csv = dir + "/gd.csv";
  ASSERT_EQ(eos_table_program(o), 0);
  const SimConfig c = parse_config_text("", "test", o.overrides);
  ASSERT_EQ(c.granular.closure, TransportClosure::garzo_dufty);
  expect_table_equals_solver(o, c, "garzo_dufty");
  for (const auto& r : test::read_csv_numbers(o.csv))
    EXPECT_GT(r.at("dufour"), 0.0) << "nu = " << r.at("nu");  // e = 0.7
  std::remove(o.csv.c_str());
  std::remove(dir.c_str());
}

TEST(EosTable, SetOverridesAndConfigFilesAreARunsKeys) {
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  EosTableOptions o;
  o.nu_lo = 1e-4;
  o.nu_hi = 0.3;
  o.rows = 6;
  o.overrides = {"granular.e=0.9", "granular.ell_max=3.5"};
  o.csv = dir + "/set.csv";
  ASSERT_EQ(eos_table_program(o), 0);
  expect_table_equals_solver(o, parse_config_text("", "test", o.overrides), "--set");

  const std::string cfg = dir + "/run.toml";
  std::ofstream(cfg) << "[granular]\ne = 0.8\nnu_max = 0.64\nnu_cap = 0.62\n[output]\ndir = \"nowhere\"\n";
  EosTableOptions f = o;
  f.config_path = cfg;
  f.overrides = {"granular.ell_max=20"};
  f.csv = dir + "/file.csv";
  ASSERT_EQ(eos_table_program(f), 0);
  expect_table_equals_solver(f, parse_config_file(cfg, f.overrides), "config file");

  // a bad key is refused like a run's, and nothing is written
  EosTableOptions bad = o;
  bad.overrides = {"granular.e=1.5"};
  bad.csv = dir + "/bad.csv";
  EXPECT_EQ(eos_table_program(bad), 2);
  EXPECT_FALSE(std::ifstream(bad.csv).good());
  for (const char* p : {"/set.csv", "/file.csv", "/run.toml"}) std::remove((dir + p).c_str());
  std::remove(dir.c_str());
}
