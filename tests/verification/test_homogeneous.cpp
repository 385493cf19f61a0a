// Homogeneous and linear-mode tests in periodic boxes: Haff's law (with time-order checks), the
// sound speed of a standing wave, shear-wave and heat-mode decay (physics-brief §9.1, §9.2, §9.4).
#include <gtest/gtest.h>

#include <cmath>

#include "problems.hpp"

using namespace granhydro;

namespace {

constexpr double kNu = 0.1;

// 0D cooling: one cell, no directions active. Fixed dt = dt_max (the CFL limits are far larger).
// The order tests integrate the loss inside the RK stages (parabolic = explicit); the split scheme
// integrates it exactly (test_super_time_step.cpp).
double haff_error(Integrator integ, double dt, double t_end, double* max_rel = nullptr,
                  Parabolic parabolic = Parabolic::explicit_stages) {
  SimConfig c = test::periodic_box(1, 1, 1, 1.0, 1.0, 1.0);
  c.granular.e = 0.7;
  c.init.nu0 = kNu;
  c.init.T0 = 1.0;
  c.numerics.integrator = integ;
  c.numerics.parabolic = parabolic;
  c.numerics.dt_max = dt;
  c.numerics.dt_growth = 10.0;
  Simulation sim(c);
  const Granular& g = c.granular;
  const double rate = 4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(kNu);  // 1/t0 at T0 = 1
  double worst = 0.0;
  while (sim.time() < t_end * (1 - 1e-12)) {
    sim.step();
    const double exact = 1.0 / ((1 + sim.time() * rate) * (1 + sim.time() * rate));
    worst = std::fmax(worst, std::fabs(sim.primitive(PT)[0] - exact) / exact);
  }
  if (max_rel) *max_rel = worst;
  const double exact = 1.0 / ((1 + t_end * rate) * (1 + t_end * rate));
  return std::fabs(sim.primitive(PT)[0] - exact);
}

}  // namespace

TEST(Haff, Rk2WithinHalfPercentToFiveT0) {
  const Granular g = SimConfig{}.granular;
  const double t0 = 1.0 / (4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(kNu));
  double worst = 0.0;
  haff_error(Integrator::rk2, 0.05 * t0, 5 * t0, &worst);
  EXPECT_LT(worst, 5e-3);
}

TEST(Haff, ObservedTimeOrder) {
  const Granular g = SimConfig{}.granular;
  const double t0 = 1.0 / (4.0 / std::sqrt(kPi) * (1 - g.e * g.e) * g.G(kNu));
  const double e1 = haff_error(Integrator::euler, 0.1 * t0, 2 * t0),
               e2 = haff_error(Integrator::euler, 0.05 * t0, 2 * t0);
  const double r1 = haff_error(Integrator::rk2, 0.1 * t0, 2 * t0), r2 = haff_error(Integrator::rk2, 0.05 * t0, 2 * t0);
  const double p_euler = std::log2(e1 / e2), p_rk2 = std::log2(r1 / r2);
  EXPECT_NEAR(p_euler, 1.0, 0.15);
  EXPECT_NEAR(p_rk2, 2.0, 0.2);
}

namespace {

// A standing isentropic sound wave n = n0 (1 + eps cos kx) in a periodic x box, transport and loss
// off; returns the measured sound speed from the zero crossings of u at x = L/4.
double measured_sound_speed(double nu, int nx) {
  const double L = 40.0, k = 2 * kPi / L, eps = 1e-4;
  SimConfig c = test::periodic_box(nx, 1, 1, L, 1.0, 1.0);
  c.numerics.transport = false;
  c.numerics.collisional_loss = false;
  c.granular.e = 0.7;  // only the EOS matters here (loss off)
  const Granular g = c.granular;
  Simulation sim(c);
  const double n0 = g.number_density(nu), T0 = 1.0;
  const double dTdn = (2.0 / 3.0) * T0 * g.chi(nu) / n0;  // (dT/dn)_s = (2/3) T chi / n
  sim.set_state([&](double x, double, double) {
    PointState s;
    s.n = n0 * (1 + eps * std::cos(k * x));
    s.T = T0 + dTdn * (s.n - n0);
    return s;
  });
  const double c_exact = g.sound_speed(n0, T0);
  const double period = L / c_exact;
  const int probe = nx / 4;  // cell centre at x = L/4 + dx/2: u ~ sin(kx) sin(wt)
  std::vector<double> crossings;
  double t_prev = 0, u_prev = 0;
  while (sim.time() < 2.6 * period && crossings.size() < 5) {
    sim.step(period / 200);
    const double u = sim.primitive(PVX)[probe];
    if (sim.steps() > 1 && u_prev * u < 0) crossings.push_back(t_prev + (sim.time() - t_prev) * u_prev / (u_prev - u));
    t_prev = sim.time();
    u_prev = u;
  }
  if (crossings.size() < 5) return 0.0;
  const double measured_period = (crossings[4] - crossings[0]) / 2.0;  // crossings are half periods apart
  return L / measured_period;
}

}  // namespace

TEST(SoundSpeed, StandingWaveAtNu005) {
  const Granular g = SimConfig{}.granular;
  const double c = measured_sound_speed(0.05, 64), exact = g.sound_speed(g.number_density(0.05), 1.0);
  EXPECT_LT(std::fabs(c - exact) / exact, 0.01) << "measured " << c << " expected " << exact;
}

TEST(SoundSpeed, StandingWaveAtNu03) {
  const Granular g = SimConfig{}.granular;
  const double c = measured_sound_speed(0.3, 64), exact = g.sound_speed(g.number_density(0.3), 1.0);
  EXPECT_LT(std::fabs(c - exact) / exact, 0.01) << "measured " << c << " expected " << exact;
}

TEST(LinearModes, ShearWaveDecayElastic) {
  const double L = 32.0, k = 2 * kPi / L, U = 1e-3;
  SimConfig c = test::periodic_box(64, 1, 1, L, 1.0, 1.0);
  c.init.nu0 = 0.2;
  Simulation sim(c);
  const double rate = test::set_shear_wave(sim, 0.2, L, U);
  const double t_end = 0.5 / rate;
  sim.advance_to(t_end);
  const double amp = test::fourier_amplitude(sim.primitive(PVY), L / 64, k, 0.0, false);
  const double measured = -std::log(amp / U) / t_end;
  EXPECT_LT(std::fabs(measured - rate) / rate, 0.02) << measured << " vs " << rate;
}

TEST(LinearModes, HeatModeDecayElastic) {
  const double L = 32.0, k = 2 * kPi / L, eps = 1e-4, T0 = 1.0;
  SimConfig c = test::periodic_box(64, 1, 1, L, 1.0, 1.0);
  c.init.nu0 = 0.2;
  Simulation sim(c);
  const double rate = test::set_heat_mode(sim, 0.2, L, eps);
  const double t_end = 0.5 / rate;
  sim.advance_to(t_end);
  const double amp = test::fourier_amplitude(sim.primitive(PT), L / 64, k, T0, true);
  const double measured = -std::log(amp / (eps * T0)) / t_end;
  EXPECT_LT(std::fabs(measured - rate) / rate, 0.02) << measured << " vs " << rate;
}
