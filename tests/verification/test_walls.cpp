// The plate and ceiling: a wall only pushes (the total normal stress it exerts is >= 0), a
// resting layer feels exactly its weight, free-slip walls exert no shear on frictionless grains;
// and the floors report exactly the mass and energy they put into the state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "problems.hpp"

using namespace granhydro;

namespace {

SimConfig column(int nz, double Lz) {
  SimConfig c;
  c.grid = GridConfig{1, 1, nz, 1.0, 1.0, Lz, false};
  c.init.perturbation = 0.0;
  return c;
}

}  // namespace

// The layer rests on the plate until g_eff = g (1 + Gamma cos 2 pi f t) turns negative at
// ft = 0.30 (Gamma = 3), then the plate falls away faster than gravity: it may push while the layer
// is still on it, it must never pull (before the fix the viscous normal stress pulled with up to
// ~18% of the layer's weight during take-off), and once the layer is off the plate feels only the
// dilute gas below it.
namespace {

// The plate force over a departing layer's take-off and flight, in units of its weight: the
// smallest of a step, and the largest in flight.
void departing_layer_forces(Parabolic parabolic, double& f_min, double& f_flight) {
  SimConfig c = column(160, 80.0);
  c.drive.Gamma = 3.0;
  c.numerics.parabolic = parabolic;
  Simulation sim(c);
  const double P = sim.plate().period(), weight = sim.totals().mass;  // g = 1
  f_min = 1e300;
  f_flight = 0;
  while (sim.time() < 0.6 * P) {
    sim.step();
    const double f = sim.diagnostics().plate_force / weight, ft = sim.time() / P;
    f_min = std::fmin(f_min, f);
    if (ft > 0.45) f_flight = std::fmax(f_flight, std::fabs(f));
  }
  std::printf("plate force / weight: min %.3g, largest in flight (ft 0.45-0.6) %.3g\n", f_min, f_flight);
}

}  // namespace

TEST(Walls, DepartingLayerIsNeverPulledAndFeelsNoForceInFlight) {
  double f_min, f_flight;
  departing_layer_forces(Parabolic::explicit_stages, f_min, f_flight);
  EXPECT_GE(f_min, 0.0) << "the plate pulled on the layer";
  EXPECT_LT(f_flight, 1e-3) << "the layer in flight still feels the plate";
}

TEST(Walls, DepartingLayerIsNotPulledWithSuperTimeStepping) {
  // Split, every stage obeys the rule on its own state (the viscous pull may cancel that state's
  // wall pressure, never exceed it), but the hyperbolic and parabolic parts see the wall at
  // slightly different states, so a step's net force can dip below zero by that lag: measured
  // -0.5% of the weight here. Without the rule in the parabolic stages it is -23%.
  double f_min, f_flight;
  departing_layer_forces(Parabolic::rkl2, f_min, f_flight);
  EXPECT_GE(f_min, -0.01) << "the plate pulled on the layer";
  EXPECT_LT(f_flight, 1e-3) << "the layer in flight still feels the plate";
}

TEST(Walls, CeilingNeverPullsEither) {
  // A gas thrown down at the plate rebounds up to the ceiling and leaves it again.
  SimConfig c = column(80, 40.0);
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  c.init.profile = InitProfile::uniform;
  c.init.nu0 = 0.05;
  Simulation sim(c);
  sim.set_state([](double, double, double z) {
    PointState s;
    s.n = 0.1;
    s.T = 0.1;
    s.u[2] = z < 20 ? -2.0 : 2.0;  // both walls hit, then left
    return s;
  });
  double top_min = 1e300, bottom_min = 1e300;
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    top_min = std::fmin(top_min, sim.diagnostics().ceiling_force);
    bottom_min = std::fmin(bottom_min, sim.diagnostics().plate_force);
  }
  EXPECT_GE(top_min, 0.0);
  EXPECT_GE(bottom_min, 0.0);
}

TEST(Walls, RestingLayerFeelsExactlyItsWeight) {
  SimConfig c = column(40, 20.0);
  c.floors.nu_floor = 1e-20;  // the top of the layer (nu ~ 1e-9) stays above it: floors add no momentum
  c.drive.Gamma = 0.0;
  c.granular.e = 1.0;  // elastic: the isothermal hydrostatic layer is an exact steady state
  Simulation sim(c);
  const double weight = sim.totals().mass;  // g = 1
  // The reported wall forces are the fluxes the state felt: the momentum balance
  // P_z(t) - P_z(0) = sum_steps dt (F_plate - F_ceiling - m g) holds to round-off, and averaged
  // over the layer's small acoustic ringing the plate carries exactly the weight.
  double impulse = 0, t_late = 0, impulse_late = 0;
  const double p0 = sim.totals().momentum[2];
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    const StepDiagnostics& d = sim.diagnostics();
    const double dt = sim.last_dt_taken();
    impulse += dt * (d.plate_force - d.ceiling_force - sim.totals().mass);
    if (s >= 1000) {
      t_late += dt;
      impulse_late += dt * (d.plate_force - d.ceiling_force);
    }
  }
  EXPECT_EQ(sim.counters().nu_floor_cells + sim.counters().T_floor_cells, 0);
  EXPECT_NEAR(sim.totals().momentum[2] - p0, impulse, 1e-10 * weight * sim.time());
  // what the average misses is the layer's own slow settling, dP_z/dt
  EXPECT_NEAR(impulse_late / t_late, weight, 1e-3 * weight);
}

// Frictionless grains keep their tangential velocity at a smooth wall: with free-slip (the
// default) a gas streaming along the plate keeps its momentum to round-off; no-slip brakes it.
TEST(Walls, FreeSlipIsTheDefaultAndExertsNoShear) {
  EXPECT_EQ(SimConfig{}.walls.slip, WallSlip::free_slip);
  for (WallSlip slip : {WallSlip::free_slip, WallSlip::no_slip}) {
    SimConfig c;
    c.grid = GridConfig{8, 1, 16, 8.0, 1.0, 16.0, false};
    c.drive.g = 0.0;
    c.drive.Gamma = 0.0;
    c.granular.e = 1.0;
    c.walls.slip = slip;
    Simulation sim(c);
    sim.set_state([](double x, double, double z) {
      PointState s;
      s.n = 0.4 * (1 + 0.1 * std::sin(0.7 * x + 0.3 * z));
      s.T = 1.0;
      s.u[0] = 0.5;
      return s;
    });
    const double p0 = sim.totals().momentum[0];
    for (int s = 0; s < 300; ++s) sim.step();
    const double p = sim.totals().momentum[0];
    if (slip == WallSlip::free_slip)
      EXPECT_NEAR(p, p0, 1e-12 * p0) << "free-slip walls exerted a shear stress";
    else
      EXPECT_LT(p, 0.99 * p0) << "no-slip walls should brake the stream";
  }
}

// A dilute gas streaming up at three times its sound speed leaves the plate: the cells behind it
// fall below the density floor every step. Walls at rest, no gravity, e = 1: mass and energy are
// conserved by the scheme, so their change must equal what the floors report (before the fix the
// RK2 mid-step floors were counted in full although the RK average keeps half of them).
TEST(Floors, ReportedMassAndEnergyEqualTheChangeOfTheTotals) {
  for (Integrator integ : {Integrator::rk2, Integrator::euler}) {
    SimConfig c = column(100, 100.0);
    c.drive.g = 0.0;
    c.drive.Gamma = 0.0;
    c.granular.e = 1.0;
    c.numerics.integrator = integ;
    Simulation sim(c);
    const Granular g = c.granular;
    const double n0 = g.number_density(3.0 * c.floors.nu_floor);
    sim.set_state([n0](double, double, double) {
      PointState s;
      s.n = n0;
      s.T = 1.0;
      s.u[2] = 5.0;
      return s;
    });
    const Totals t0 = sim.totals();
    const Counters k0 = sim.counters();
    for (int s = 0; s < 400; ++s) sim.step();
    const Totals t = sim.totals();
    const Counters& k = sim.counters();
    const double dm = k.mass_added - k0.mass_added, de = k.energy_added - k0.energy_added;
    std::printf("%s: floors %.0f cells, mass added %.6g (measured %.6g), energy added %.6g (measured %.6g)\n",
                integ == Integrator::rk2 ? "rk2" : "euler", k.nu_floor_cells, dm, t.mass - t0.mass, de,
                t.energy - t0.energy);
    ASSERT_GT(k.nu_floor_cells, 100) << "the floors did not act: the test tests nothing";
    EXPECT_GT(dm, 0.01 * t0.mass);
    EXPECT_NEAR(t.mass - t0.mass, dm, 1e-12 * t0.mass);
    EXPECT_NEAR(t.energy - t0.energy, de, 1e-12 * t0.energy);
  }
}
