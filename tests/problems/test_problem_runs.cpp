// The wave problems run: the sound wave of configs/verification/sound_wave.toml travels at the
// adiabatic sound speed without changing shape, only as the eigenmode does; the shear wave decays
// at the viscous rate (physics-brief §9.2, §9.4).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "granhydro/config/config_file.hpp"
#include "granhydro/driver/simulation.hpp"

// The repository's configs/ folder (set by tests/problems/tests.cmake).
#ifndef GRANHYDRO_CONFIGS
#define GRANHYDRO_CONFIGS "configs"
#endif

using namespace granhydro;

namespace {

// The sin(kx) and cos(kx) coefficients of f - mean over the cells of an x profile.
struct Mode {
  double sin, cos;
};
Mode fourier(const std::vector<double>& f, double mean, int modes) {
  Mode m{0, 0};
  const double k = 2 * kPi * modes / f.size();  // per cell
  for (size_t i = 0; i < f.size(); ++i) {
    m.sin += 2.0 * (f[i] - mean) * std::sin(k * (i + 0.5)) / f.size();
    m.cos += 2.0 * (f[i] - mean) * std::cos(k * (i + 0.5)) / f.size();
  }
  return m;
}

SimConfig sound_wave_config() {
  return parse_config_file(std::string(GRANHYDRO_CONFIGS) + "/verification/sound_wave.toml");
}

}  // namespace

// A quarter period after the start, the right-going wave sin(k(x - ct)) has become -cos(kx), in n,
// u and T alike. A start that is not the eigenmode (T unperturbed, say) also launches a left-going
// wave (+cos kx) and a standing entropy mode (sin kx), which this sees at once.
TEST(SoundWave, MovesAQuarterWavelengthInAQuarterPeriodAsTheEigenmode) {
  const SimConfig c = sound_wave_config();
  const Granular g = c.granular;
  const double nu = c.problem.state.nu, T0 = c.problem.state.T;
  const double n0 = g.number_density(nu), c0 = g.sound_speed(n0, T0);
  const double eps = c.problem.amplitude * T0 * g.chi(nu) / (c0 * c0);  // dn/n
  Simulation sim(c);
  sim.advance_to(0.25 * c.grid.Lx / c0);
  const Mode n = fourier(sim.primitive(PN), n0, 1), u = fourier(sim.primitive(PVX), 0.0, 1);
  const Mode T = fourier(sim.primitive(PT), T0, 1);
  std::printf("quarter period: n (sin, cos)/(eps n0) = (%.4f, %.4f); u/(c eps) = (%.4f, %.4f)\n", n.sin / (eps * n0),
              n.cos / (eps * n0), u.sin / (c0 * eps), u.cos / (c0 * eps));
  EXPECT_NEAR(n.cos / (eps * n0), -1.0, 0.01);
  EXPECT_NEAR(n.sin / (eps * n0), 0.0, 0.01);
  EXPECT_NEAR(u.cos / (c0 * eps), -1.0, 0.01);
  EXPECT_NEAR(u.sin / (c0 * eps), 0.0, 0.01);
  const double dT = (2.0 / 3.0) * g.chi(nu) * eps * T0;
  EXPECT_NEAR(T.cos / dT, -1.0, 0.01);
  EXPECT_NEAR(T.sin / dT, 0.0, 0.01);
}

// After one period, L / c, the wave is back where it started, at the linear theory's amplitude
// (inviscid: undamped) to within the scheme's dissipation at 64 cells per wavelength.
TEST(SoundWave, ReturnsAfterOnePeriodWithItsAmplitude) {
  const SimConfig c = sound_wave_config();
  const Granular g = c.granular;
  const double nu = c.problem.state.nu, n0 = g.number_density(nu), c0 = g.sound_speed(n0, c.problem.state.T);
  const double eps = c.problem.amplitude * c.problem.state.T * g.chi(nu) / (c0 * c0);
  Simulation sim(c);
  sim.advance_to(c.grid.Lx / c0);
  const Mode n = fourier(sim.primitive(PN), n0, 1);
  std::printf("one period: n (sin, cos)/(eps n0) = (%.5f, %.5f)\n", n.sin / (eps * n0), n.cos / (eps * n0));
  EXPECT_NEAR(n.sin / (eps * n0), 1.0, 0.01);
  EXPECT_NEAR(n.cos / (eps * n0), 0.0, 0.01);
}

// The centred flux (numerics.riemann = "central", BD11's centred differences) carries the same wave
// with no numerical dissipation. In space centred differences give omega = c sin(k dx)/dx; RK2
// multiplies the mode by 1 + iy - y^2/2 a step (y = omega dt): |.|^2 = 1 + y^4/4, a slight growth
// (the centred scheme has no damping of its own: the physical dissipation must stabilise it), and
// a phase of atan2(y, 1 - y^2/2). After one period the amplitude is that growth to 1e-5 (the
// MUSCL-HLL run above loses 1e-3, its limiter clipping the extrema), and the phase lag is
// 2 pi - (steps) x that phase, to 2%: a lag of ~2 pi (k dx)^2/6 in space less a lead of y^3/6 a
// step, both second order at a fixed Courant number, so it falls 4x from 32 to 64 cells a
// wavelength. A reconstructed or upwinded flux fails the amplitude, a first-order one the ratio.
TEST(SoundWave, CentralFluxKeepsTheAmplitudeAndLagsAtSecondOrder) {
  double lag[2];
  for (const int cells : {32, 64}) {
    SimConfig c = sound_wave_config();
    c.numerics.riemann = Riemann::central;
    c.grid.nx = cells;
    c.numerics.dt_max *= 64.0 / cells;  // the same Courant number
    const Granular g = c.granular;
    const double nu = c.problem.state.nu, n0 = g.number_density(nu), c0 = g.sound_speed(n0, c.problem.state.T);
    const double eps = c.problem.amplitude * c.problem.state.T * g.chi(nu) / (c0 * c0);
    const double t_end = c.grid.Lx / c0, dt = c.numerics.dt_max, dx = c.grid.Lx / cells;
    Simulation sim(c);
    sim.advance_to(t_end);
    const Mode n = fourier(sim.primitive(PN), n0, 1);
    const double amplitude = std::hypot(n.sin, n.cos) / (eps * n0);
    // sin(kx + lag) = sin(kx) cos(lag) + cos(kx) sin(lag)
    const int at = cells == 64 ? 1 : 0;
    lag[at] = std::atan2(n.cos, n.sin);
    const double k = 2 * kPi / c.grid.Lx, y = c0 * std::sin(k * dx) / dx * dt;
    const double steps = t_end / dt, expected = 2 * kPi - steps * std::atan2(y, 1.0 - 0.5 * y * y);
    const double growth = std::pow(1.0 + 0.25 * y * y * y * y, 0.5 * steps);
    std::printf("central, %d cells: amplitude %.7f (%.7f), phase lag %.6f (%.6f)\n", cells, amplitude, growth, lag[at],
                expected);
    EXPECT_NEAR(amplitude, growth, 1e-5) << cells;
    EXPECT_NEAR(lag[at], expected, 0.02 * expected) << cells;
  }
  EXPECT_NEAR(lag[0] / lag[1], 4.0, 0.1);
}

// The shear wave decays at mu k^2 / n (elastic, brief §9.2), as test_homogeneous.cpp's wave set
// by hand does.
TEST(ShearWave, DecaysAtTheViscousRate) {
  SimConfig c;
  c.grid = GridConfig{64, 1, 1, 32.0, 1.0, 1.0, true};
  c.granular.e = 1.0;
  c.granular.ell_max = 0.0;
  c.drive.g = 0.0;
  c.problem.name = ProblemKind::shear_wave;
  c.problem.state = FlowState{0.2, 0.0, 0.0, 0.0, 1.0};
  c.problem.amplitude = 1e-3;
  c.run.t_end = 1.0;  // a run must end to be valid; the test advances the Simulation itself
  validate(c);
  const Granular g = c.granular;
  const double n0 = g.number_density(0.2), k = 2 * kPi / 32.0;
  const double rate = g.shear_viscosity(n0, 1.0) * k * k / n0, U = 1e-3 * g.sound_speed(n0, 1.0);
  Simulation sim(c);
  const double t_end = 0.5 / rate;
  sim.advance_to(t_end);
  const Mode uy = fourier(sim.primitive(PVY), 0.0, 1);
  const double measured = -std::log(uy.sin / U) / t_end;
  EXPECT_LT(std::fabs(measured - rate) / rate, 0.02) << measured << " vs " << rate;
}
