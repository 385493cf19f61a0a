// The long verification run (label `long`, run alone with both cores): BD11's layer in the
// quasi-2D 168 x 160 box at Delta = sigma for 10 cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "problems.hpp"

using namespace granhydro;

TEST(Shaken, QuasiTwoDimensionalBoxStaysFiniteFor10Cycles) {
  Simulation sim(test::verification_config("quasi2d_box.toml"));  // Delta = sigma
  const double P = sim.plate().period();
  for (int cycle = 1; cycle <= 10; ++cycle) {
    sim.advance_to(cycle * P);
    const Totals t = sim.totals();
    std::printf("cycle %2d: steps %ld, mass %.6f, floor mass %.3g, Ma(1%%) %.2f\n", cycle, sim.steps(), t.mass,
                sim.counters().mass_added, sim.mass_fraction_max(CellQuantity::mach));
    std::fflush(stdout);
    ASSERT_TRUE(std::isfinite(t.energy));
  }
  EXPECT_LT(sim.counters().mass_added / sim.totals().mass, 0.02);
}
