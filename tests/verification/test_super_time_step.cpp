// RKL2 super-time-stepping and the exact collisional cooling (numerics/super_time_step.hpp):
// linear modes decay at their closed-form rates with dt far beyond the explicit parabolic limit,
// the split step converges at second order in dt, and Haff's law is exact at any dt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "granhydro/diagnostics/cycle_stats.hpp"

#include "problems.hpp"

using namespace granhydro;

namespace {

constexpr double kL = 32.0, kNu = 0.2;
constexpr int kNx = 256;  // dx = 1/8: the parabolic limit (~dx^2) is ~20x below the acoustic (~dx)

SimConfig mode_box(double dt_max = 1.0, int fixed_stages = 0) {
  SimConfig c = test::periodic_box(kNx, 1, 1, kL, 1.0, 1.0);
  c.init.nu0 = kNu;
  c.numerics.parabolic = Parabolic::rkl2;
  c.numerics.dt_max = dt_max;
  c.numerics.sts_fixed_stages = fixed_stages;
  return c;
}

// Runs to t_end and returns the largest ratio of the step taken to the forward-Euler limit of the
// parabolic part (the smaller of the viscous and thermal limits, without the safety factor
// cfl_diffusive, so that the ratio does not move with the default), and the stages of a step.
struct StepStats {
  double ratio = 0;
  int stages = 0;
};
StepStats advance(Simulation& sim, double t_end) {
  StepStats st;
  while (sim.time() < t_end * (1 - 1e-12)) {
    const double euler_limit = std::fmin(sim.limits().viscous, sim.limits().thermal);
    sim.step_towards(t_end);
    if (sim.steps() > 1) st.ratio = std::fmax(st.ratio, sim.last_dt_taken() / euler_limit);
    st.stages = std::max(st.stages, sim.last_step().sts_stages);
  }
  return st;
}

enum class Mode { shear, heat };

// The mode's amplitude at t_end (fixed dt = dt_max when given) and the closed-form rate.
double mode_amplitude(Mode m, double t_end, double dt_max, double* rate, StepStats* st = nullptr, int fixed_stages = 0,
                      Parabolic parabolic = Parabolic::rkl2) {
  SimConfig c = mode_box(dt_max, fixed_stages);
  c.numerics.parabolic = parabolic;
  Simulation sim(c);
  // small enough that the modes are linear to well below the time-discretization errors
  // (viscous heating is O(eps^2))
  const double eps = m == Mode::shear ? 1e-5 : 1e-5;
  *rate = m == Mode::shear ? test::set_shear_wave(sim, kNu, kL, eps) : test::set_heat_mode(sim, kNu, kL, eps);
  const StepStats s = advance(sim, t_end);
  if (st) *st = s;
  const double k = 2 * kPi / kL;
  return m == Mode::shear ? test::fourier_amplitude(sim.primitive(PVY), kL / kNx, k, 0.0, false) / eps
                          : test::fourier_amplitude(sim.primitive(PT), kL / kNx, k, 1.0, true) / eps;
}

void expect_closed_form_decay(Mode m) {
  double rate = 0;
  mode_amplitude(m, 0.0, 1.0, &rate);
  const double t_end = 0.5 / rate;
  StepStats st;
  const double amp = mode_amplitude(m, t_end, 1.0, &rate, &st);
  const double measured = -std::log(amp) / t_end;
  EXPECT_LT(std::fabs(measured - rate) / rate, 0.02) << measured << " vs " << rate;
  // the point of the test: steps far beyond the explicit limit, taken in a handful of stages (6.4x
  // the forward-Euler limit here, 16x the explicit scheme's step at cfl_diffusive = 0.4)
  EXPECT_GT(st.ratio, 4.0);
  EXPECT_GE(st.stages, 2 * 4);
}

// Observed order in dt: the amplitude error at t_end for dt, dt/2, dt/4, dt/8 (8-1x the explicit
// parabolic limit, within the acoustic one) against a reference from the explicit scheme at its own
// limit (~dt/20), as the least-squares slope of log error against log dt: successive ratios
// scatter by +-0.25 around it (the heat mode's small sound content). The RKL2 stage count is held
// at what the largest dt needs (NumericsConfig::sts_fixed_stages says why).
void expect_second_order_in_dt(Mode m, double dt) {
  double rate = 0;
  mode_amplitude(m, 0.0, 1.0, &rate);
  const double t_end = 0.25 / rate;
  const double ref = mode_amplitude(m, t_end, 1.0, &rate, nullptr, 0, Parabolic::explicit_stages);
  constexpr int kRuns = 4;
  double x[kRuns], y[kRuns], mx = 0, my = 0;
  for (int r = 0; r < kRuns; ++r) {
    const double h = dt / (1 << r);
    const double err = std::fabs(mode_amplitude(m, t_end, h, &rate, nullptr, 8) - ref);
    std::printf("dt %g: amplitude error %.4g\n", h, err);
    x[r] = std::log(h);
    y[r] = std::log(err);
    mx += x[r] / kRuns;
    my += y[r] / kRuns;
  }
  double sxy = 0, sxx = 0;
  for (int r = 0; r < kRuns; ++r) {
    sxy += (x[r] - mx) * (y[r] - my);
    sxx += (x[r] - mx) * (x[r] - mx);
  }
  EXPECT_GE(sxy / sxx, 1.8);
}

}  // namespace

TEST(SuperTimeStep, ShearWaveDecaysAtTheClosedFormRateFarBeyondTheExplicitLimit) {
  expect_closed_form_decay(Mode::shear);
}

TEST(SuperTimeStep, HeatModeDecaysAtTheClosedFormRateFarBeyondTheExplicitLimit) {
  expect_closed_form_decay(Mode::heat);
}

TEST(SuperTimeStep, ShearWaveSecondOrderInDt) { expect_second_order_in_dt(Mode::shear, 0.02); }

TEST(SuperTimeStep, HeatModeSecondOrderInDt) { expect_second_order_in_dt(Mode::heat, 0.02); }

namespace {

// One cell, no directions: only the collisional cooling acts. Fixed dt = dt_max.
Simulation cooling_cell(double nu, double dt) {
  SimConfig c = test::periodic_box(1, 1, 1, 1.0, 1.0, 1.0);
  c.granular.e = 0.7;
  c.init.nu0 = nu;
  c.init.T0 = 1.0;
  c.numerics.parabolic = Parabolic::rkl2;
  c.numerics.dt_max = dt;
  c.numerics.dt_growth = 10.0;
  return Simulation(c);
}

// Haff's law T(t) = T0 / (1 + t/t0)^2, t0 = 1 / ((4/sqrt(pi)) (1 - e^2) G sqrt(T0)).
double haff(const Granular& g, double nu, double t) {
  const double rate = 4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(nu);
  return 1.0 / ((1 + t * rate) * (1 + t * rate));
}

}  // namespace

TEST(SuperTimeStep, HaffsLawIsExactAtAnyStep) {
  const Granular g = SimConfig{}.granular;
  for (const double nu : {0.1, 0.4}) {
    const double t0 = 1.0 / (4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(nu));
    for (const double dt : {0.05 * t0, 0.5 * t0, 3.0 * t0}) {
      Simulation sim = cooling_cell(nu, dt);
      double worst = 0;
      for (int s = 0; s < 20; ++s) {
        sim.step();
        worst = std::fmax(worst, std::fabs(sim.primitive(PT)[0] / haff(g, nu, sim.time()) - 1));
      }
      EXPECT_LT(worst, 1e-12) << "nu " << nu << " dt/t0 " << dt / t0;
    }
  }
}

TEST(SuperTimeStep, ColdDenseCellStaysPositiveAtAStepFarBeyondItsCoolingTime) {
  // At nu = 0.62 the cooling time is ~1e-2 t0 of the dilute gas; an explicit loss term would take
  // T negative in one step of 100 cooling times. The exact solution cannot.
  const Granular g = SimConfig{}.granular;
  const double nu = 0.62;
  const double t_cool = 1.0 / (4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(nu));
  Simulation sim = cooling_cell(nu, 100 * t_cool);
  for (int s = 0; s < 10; ++s) {
    sim.step();
    const double T = sim.primitive(PT)[0];
    ASSERT_GT(T, 0.0);
    EXPECT_LT(std::fabs(T / haff(g, nu, sim.time()) - 1), 1e-12);
  }
  EXPECT_EQ(sim.counters().T_floor_cells, 0.0);
}

namespace {

// Cycle rows of the shaken column (configs/verification/shaken_column.toml, Delta z = sigma/2),
// with the 1%-mass Ma of every step.
// cfl_diffusive <= 0: the default.
std::vector<CycleRow> column_cycles(Parabolic parabolic, double cfl, int cycles, double cfl_diffusive = 0) {
  SimConfig c = test::verification_config("shaken_column.toml");
  c.numerics.parabolic = parabolic;
  c.numerics.cfl = cfl;
  if (cfl_diffusive > 0) c.numerics.cfl_diffusive = cfl_diffusive;
  Simulation sim(c);
  sim.set_per_step_diagnostics(true);
  const double P = sim.plate().period();
  CycleStats stats(P, sim.totals().mass * c.drive.g);
  std::vector<CycleRow> rows;
  while (sim.time() < cycles * P * (1 - 1e-12)) {
    sim.step_towards(cycles * P);
    if (stats.add(sim.time(), sim.last_dt_taken(), sim.diagnostics(), sim.counters().fallback_cells))
      rows.push_back(stats.done());
  }
  return rows;
}

// A landing at the very end of a cycle shows as ft ~ 0 of the next row: read it as ~1.
double landing(const CycleRow& r) { return r.landing_phase < 0.5 ? r.landing_phase + 1.0 : r.landing_phase; }

}  // namespace

TEST(SuperTimeStep, ShakenColumnAgreesWithTheExplicitScheme) {
  // Measured over cycles 6-11 (docs/numerics.md): take-off 0.3870 vs 0.3871, Ma_max 16.61 vs 16.65
  // at cfl 0.1; at the default 0.4 Ma_max is 16.94 (+2%): the hyperbolic RK2's own time error, the
  // explicit run's dt being ~20x smaller. With the parabolic part clipped at the wall on its own
  // (no offset by the wall pressure) take-off moves to 0.402 (+4%) and this test fails.
  const int cycles = 8;
  // The reference: the explicit scheme at the parabolic safety factor it was measured with (0.4);
  // RKL2 at the default one.
  const std::vector<CycleRow> ex = column_cycles(Parabolic::explicit_stages, 0.4, cycles, 0.4);
  const std::vector<CycleRow> sts = column_cycles(Parabolic::rkl2, 0.2, cycles);
  ASSERT_EQ(ex.size(), size_t(cycles));
  ASSERT_EQ(sts.size(), size_t(cycles));
  for (int c = 6; c < cycles; ++c) {
    std::printf("cycle %d: take-off %.4f vs %.4f, landing %.4f vs %.4f, Ma_max %.3f vs %.3f, steps %ld vs %ld\n", c,
                ex[c].takeoff_phase, sts[c].takeoff_phase, landing(ex[c]), landing(sts[c]), ex[c].ma_max, sts[c].ma_max,
                ex[c].steps, sts[c].steps);
    EXPECT_NEAR(sts[c].takeoff_phase, ex[c].takeoff_phase, 0.02 * ex[c].takeoff_phase) << c;
    EXPECT_NEAR(landing(sts[c]), landing(ex[c]), 0.02 * landing(ex[c])) << c;
    EXPECT_NEAR(sts[c].ma_max, ex[c].ma_max, 0.02 * ex[c].ma_max) << c;
    EXPECT_LT(sts[c].steps * 5, ex[c].steps);  // the point: far fewer steps
  }
}
