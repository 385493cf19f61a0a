// Conservation: mass with walls and gravity, momentum in a periodic box, total energy at e = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "problems.hpp"

using namespace granhydro;

namespace {
// A dense, lumpy gas in a walled quasi-2D box under gravity: everything the scheme does at once.
SimConfig walled_box() {
  SimConfig c = test::periodic_box(24, 1, 24, 24.0, 1.0, 24.0);
  c.grid.periodic_z = false;
  c.granular.e = 0.7;
  c.granular.ell_max = 10.0;
  c.drive = DriveConfig{2.2, 0.25, 5.4, 1.0};
  c.init.nu0 = 0.2;
  c.init.perturbation = 0.2;
  return c;
}
}  // namespace

TEST(Conservation, MassWithWallsTo1e12Over1000Steps) {
  Simulation sim(walled_box());
  const double m0 = sim.totals().mass;
  sim.advance_steps(1000);
  EXPECT_EQ(sim.counters().nu_floor_cells, 0.0);
  EXPECT_LT(std::fabs(sim.totals().mass - m0) / m0, 1e-12);
  EXPECT_GT(sim.time(), 0.0);
}

TEST(Conservation, MomentumInPeriodicBox) {
  SimConfig c = test::periodic_box(12, 8, 10, 12.0, 8.0, 10.0);
  c.granular.e = 0.7;
  c.init.nu0 = 0.3;
  c.init.perturbation = 0.3;
  Simulation sim(c);
  // give it a swirling, compressive flow
  sim.set_state(test::swirling_flow);
  const Totals a = sim.totals();
  sim.advance_steps(300);
  const Totals b = sim.totals();
  const double scale = a.mass * 0.5;
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(b.momentum[d] - a.momentum[d]) / scale, 1e-13) << d;
  EXPECT_LT(std::fabs(b.mass - a.mass) / a.mass, 1e-13);
}

// e = 1, g = 0, adiabatic walls: the total-energy form conserves energy to round-off, whatever the
// scheme dissipates (dissipated kinetic energy becomes heat). Bound: 1e-12 relative.
TEST(Conservation, TotalEnergyElasticAdiabaticWalls) {
  SimConfig c = walled_box();
  c.granular.e = 1.0;
  c.drive.g = 0.0;
  c.walls.thermal = WallThermal::adiabatic;
  Simulation sim(c);
  sim.set_state([](double x, double, double z) {
    PointState s;
    s.n = 0.4 * (1 + 0.5 * std::sin(0.3 * x) * std::sin(0.2 * z));
    s.u[0] = 0.5 * std::sin(0.26 * z);
    s.u[2] = 0.3 * std::cos(0.26 * x) * std::sin(0.13 * z);
    s.T = 1.0;
    return s;
  });
  const Totals a = sim.totals();
  sim.advance_steps(500);
  const Totals b = sim.totals();
  EXPECT_LT(std::fabs(b.energy - a.energy) / a.energy, 1e-12);
  EXPECT_LT(b.kinetic, 0.9 * a.kinetic);  // the flow did dissipate: energy moved to heat
  EXPECT_EQ(sim.counters().T_floor_cells, 0.0);
}

// The centred flux (numerics.riemann = "central") in the same walled boxes: each face's flux is
// the same for both of its cells, so mass (with gravity, where the first-order fallback takes part:
// the lumpy gas falls onto the plate) and, at e = 1 and g = 0, the total energy are conserved to
// round-off; in the elastic box the physical viscosity alone keeps the centred scheme stable, with
// no cell left to the fallback (a run that needed it, or went non-finite, fails).
TEST(Conservation, CentralFluxMassWithWallsAndElasticEnergy) {
  SimConfig c = walled_box();
  c.numerics.riemann = Riemann::central;
  Simulation sim(c);
  const double m0 = sim.totals().mass;
  sim.advance_steps(500);
  EXPECT_EQ(sim.counters().nu_floor_cells, 0.0);
  EXPECT_LT(std::fabs(sim.totals().mass - m0) / m0, 1e-12);
  c.granular.e = 1.0;
  c.drive.g = 0.0;
  Simulation elastic(c);
  const Totals a = elastic.totals();
  elastic.advance_steps(500);
  const Totals b = elastic.totals();
  EXPECT_LT(std::fabs(b.energy - a.energy) / a.energy, 1e-12);
  EXPECT_EQ(elastic.counters().T_floor_cells, 0.0);
  EXPECT_EQ(elastic.counters().fallback_cells, 0.0);
}
