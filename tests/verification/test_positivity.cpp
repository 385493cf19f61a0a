// Positivity by construction (numerics/positivity): a robustness sweep of the shaken layer over
// Gamma, f*, e, H, the grid spacing and the dimension, every run finite and conservative, the
// first-order fallback exercised and counted; and a near-vacuum Riemann problem in which the
// fallback must act and conserve mass, momentum and energy to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "problems.hpp"

using namespace granhydro;

namespace {

struct Case {
  int nx, ny, nz;
  double Lx, Ly, Lz, Gamma, fstar, e, H, cycles;
};

std::string describe(const Case& c) {
  char b[200];
  std::snprintf(b, sizeof b, "%dx%dx%d (dz %.2g) Gamma %.2g f* %.2g e %.2g H %.2g", c.nx, c.ny, c.nz, c.Lz / c.nz,
                c.Gamma, c.fstar, c.e, c.H);
  return b;
}

// Runs one case; every step must stay admissible (a SolverError fails the test). Returns the
// fallback count.
double run_case(const Case& c) {
  SimConfig cfg;
  cfg.grid = GridConfig{c.nx, c.ny, c.nz, c.Lx, c.Ly, c.Lz, false};
  cfg.drive.Gamma = c.Gamma;
  cfg.drive.fstar = c.fstar;
  cfg.drive.H = c.H;
  cfg.granular.e = c.e;
  cfg.init.perturbation = 1e-2;
  Simulation sim(cfg);
  const double m0 = sim.totals().mass - sim.counters().mass_added;  // before the initial floors
  try {
    sim.advance_to(c.cycles * sim.plate().period());
  } catch (const SolverError& e) {
    ADD_FAILURE() << describe(c) << ": " << e.what();
    return 0;
  }
  const Totals t = sim.totals();
  const Counters& k = sim.counters();
  EXPECT_TRUE(std::isfinite(t.energy)) << describe(c);
  // conservative: the mass changes only by what the floors added
  EXPECT_NEAR(t.mass, m0 + k.mass_added, 1e-11 * m0) << describe(c);
  for (double n : sim.primitive(PN)) EXPECT_GT(n, 0.0) << describe(c);
  for (double T : sim.primitive(PT)) EXPECT_GT(T, 0.0) << describe(c);
  std::printf("%-50s steps %6ld fallback %8.0f retries %.0f floor mass %.2e T floors %.0f\n", describe(c).c_str(),
              sim.steps(), k.fallback_cells, k.step_retries, k.mass_added / m0, k.T_floor_cells);
  std::fflush(stdout);
  return k.fallback_cells;
}

// A 1D column with walls, no gravity, elastic grains, and a cold dense gas thrown at the plate
// at Mach ~250 in it.
SimConfig cold_gas_column() {
  SimConfig c;
  c.grid = GridConfig{1, 1, 100, 1.0, 1.0, 100.0, false};
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  c.granular.e = 1.0;
  return c;
}

void throw_cold_gas_at_the_plate(Simulation& sim) {
  sim.set_state([](double, double, double) {
    PointState s;
    s.n = 0.5;
    s.T = 1e-4;
    s.u[2] = -5.0;
    return s;
  });
}

}  // namespace

// The 1D column of issue 7's trial (Lz = 80 sigma): at dz = sigma 19 of these 32 stopped with
// negative density at the first impact before the fallback existed.
TEST(Positivity, ColumnSweepGammaFrequencyRestitutionDepthSpacing) {
  double fallback = 0;
  for (double G : {1.5, 2.2, 3.0, 4.0})
    for (double f : {0.2, 0.25, 0.4, 0.5})
      for (double e : {0.7, 0.9}) fallback += run_case({1, 1, 80, 1, 1, 80, G, f, e, 5.4, 3});
  for (double H : {2.0, 10.0})
    for (double G : {2.2, 4.0}) fallback += run_case({1, 1, 80, 1, 1, 80, G, 0.25, 0.7, H, 3});
  for (double G : {2.2, 4.0}) fallback += run_case({1, 1, 160, 1, 1, 80, G, 0.25, 0.7, 5.4, 3});  // dz = sigma/2
  EXPECT_GT(fallback, 0) << "the sweep no longer exercises the fallback: it tests nothing";
}

// The quasi-2D box 84 x 80 at Delta = sigma stopped at Gamma = 2.4, 2.6 and 3.0.
TEST(Positivity, Quasi2dBoxAtDeltaSigma) {
  double fallback = 0;
  // through the first impact (the stops came at t = 6-7, cycle ~0.75)
  for (double G : {2.4, 2.6, 3.0}) fallback += run_case({84, 1, 80, 84, 1, 80, G, 0.25, 0.7, 5.4, 1.1});
  EXPECT_GT(fallback, 0);
}

TEST(Positivity, Small3dBox) {
  run_case({12, 4, 40, 12, 4, 40, 3.0, 0.25, 0.7, 5.4, 1.1});
  run_case({8, 8, 40, 8, 8, 40, 4.0, 0.4, 0.9, 5.4, 1.1});
}

// A cold, dense gas thrown at the plate at Mach ~250 (no gravity, e = 1): a strong shock reflects
// from the plate and the gas leaves the ceiling, opening a near-vacuum. The high-order update goes
// inadmissible there, the fallback must catch every such cell, and the scheme stays exactly
// conservative: mass and energy change only by what the floors add (walls at rest do no work).
TEST(Positivity, ColdGasThrownAtThePlateConservesMassAndEnergyToRoundOff) {
  Simulation sim(cold_gas_column());
  throw_cold_gas_at_the_plate(sim);
  const Totals t0 = sim.totals();
  const Counters k0 = sim.counters();  // the constructor's hydrostatic state was floored
  for (int s = 0; s < 2000; ++s) sim.step();
  const Totals t = sim.totals();
  const Counters& k = sim.counters();
  std::printf("fallback %.0f cells, %.0f retries, floors: %.0f nu, %.0f T\n", k.fallback_cells, k.step_retries,
              k.nu_floor_cells, k.T_floor_cells);
  EXPECT_GT(k.fallback_cells, 0) << "the problem no longer needs the fallback: it tests nothing";
  EXPECT_NEAR(t.mass, t0.mass + k.mass_added - k0.mass_added, 1e-13 * t0.mass);
  EXPECT_NEAR(t.energy, t0.energy + k.energy_added - k0.energy_added, 1e-13 * t0.energy);
  for (double n : sim.primitive(PN)) ASSERT_GT(n, 0.0);
}

// Past its CFL condition the first-order fallback is no longer guaranteed: with the acoustic and
// positivity limits relaxed threefold the cold gas at the plate leaves fallback cells inadmissible,
// and the driver must retake those steps from their start with half the dt, discarding what the
// failed attempt counted, and stay exactly conservative.
TEST(Positivity, StepsPastTheFallbacksCflConditionAreRetakenWithHalfTheDt) {
  SimConfig c = cold_gas_column();
  c.numerics.cfl = 3.0;  // not allowed in a config file (cfl <= 1): a test hook
  c.numerics.positivity_cfl = 3.0;
  Simulation sim(c);
  throw_cold_gas_at_the_plate(sim);
  const Totals t0 = sim.totals();
  const Counters k0 = sim.counters();
  for (int s = 0; s < 300; ++s) ASSERT_NO_THROW(sim.step()) << "step " << s;
  const Counters& k = sim.counters();
  std::printf("retries %.0f, fallback %.0f cells\n", k.step_retries, k.fallback_cells);
  EXPECT_GT(k.step_retries, 0) << "no step needed a retry: the test tests nothing";
  const Totals t = sim.totals();
  EXPECT_NEAR(t.mass, t0.mass + k.mass_added - k0.mass_added, 1e-13 * t0.mass);
  EXPECT_NEAR(t.energy, t0.energy + k.energy_added - k0.energy_added, 1e-12 * t0.energy);
}
