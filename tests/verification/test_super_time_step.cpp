// RKL2 super-time-stepping and the exact collisional cooling (numerics/super_time_step.hpp):
// linear modes decay at their closed-form rates with dt far beyond the explicit parabolic limit,
// the split step converges at second order in dt, and Haff's law is exact at any dt.
#include <gtest/gtest.h>

#include <cmath>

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

// Runs to t_end and returns the largest ratio of the step taken to the explicit parabolic limit
// (cfl_diffusive times the smaller of the viscous and thermal limits), and the stages of a step.
struct StepStats {
  double ratio = 0;
  int stages = 0;
};
StepStats advance(Simulation& sim, double t_end) {
  StepStats st;
  while (sim.time() < t_end * (1 - 1e-12)) {
    const double explicit_limit = sim.config().numerics.cfl_diffusive * std::fmin(sim.limits().viscous, sim.limits().thermal);
    sim.step_towards(t_end);
    if (sim.steps() > 1) st.ratio = std::fmax(st.ratio, sim.last_dt_taken() / explicit_limit);
    st.stages = std::max(st.stages, sim.last_step().sts_stages);
  }
  return st;
}

enum class Mode { shear, heat };

// The mode's amplitude at t_end (fixed dt = dt_max when given) and the closed-form rate.
double mode_amplitude(Mode m, double t_end, double dt_max, double* rate, StepStats* st = nullptr,
                      int fixed_stages = 0, Parabolic parabolic = Parabolic::rkl2) {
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
  // the point of the test: steps far beyond the explicit limit, taken in a handful of stages
  EXPECT_GT(st.ratio, 10.0);
  EXPECT_GE(st.stages, 2 * 4);
}

// Observed order in dt: the amplitude at t_end for dt, dt/2, dt/4 (beyond the explicit parabolic
// limit but within the acoustic one), against a reference from the explicit scheme at its own
// limit (~dt/10, whose error is ~100x below the smallest measured). The RKL2 stage count is held
// at what the largest dt needs (NumericsConfig::sts_fixed_stages says why).
void expect_second_order_in_dt(Mode m, double dt) {
  double rate = 0;
  mode_amplitude(m, 0.0, 1.0, &rate);
  const double t_end = 0.25 / rate;
  double err[3];
  const double ref = mode_amplitude(m, t_end, 1.0, &rate, nullptr, 0, Parabolic::explicit_stages);
  for (int r = 0; r < 3; ++r) err[r] = std::fabs(mode_amplitude(m, t_end, dt / (1 << r), &rate, nullptr, 8) - ref);
  EXPECT_GE(std::log2(err[0] / err[1]), 1.8) << err[0] << " " << err[1] << " " << err[2];
  EXPECT_GE(std::log2(err[1] / err[2]), 1.8) << err[0] << " " << err[1] << " " << err[2];
}

}  // namespace

TEST(SuperTimeStep, ShearWaveDecaysAtTheClosedFormRateFarBeyondTheExplicitLimit) {
  expect_closed_form_decay(Mode::shear);
}

TEST(SuperTimeStep, HeatModeDecaysAtTheClosedFormRateFarBeyondTheExplicitLimit) {
  expect_closed_form_decay(Mode::heat);
}

TEST(SuperTimeStep, ShearWaveSecondOrderInDt) { expect_second_order_in_dt(Mode::shear, 0.01); }

TEST(SuperTimeStep, HeatModeSecondOrderInDt) { expect_second_order_in_dt(Mode::heat, 0.01); }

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
