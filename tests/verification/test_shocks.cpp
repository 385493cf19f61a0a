// Sod's shock tube in the dilute elastic limit (chi -> 1, gamma = 5/3), transport off, against the
// exact Riemann solution (physics-brief §9.5a), with refinement.
#include <gtest/gtest.h>

#include <cmath>

#include "exact_riemann.hpp"
#include "problems.hpp"

using namespace granhydro;

namespace {

constexpr double kScale = 1e-7;  // densities and pressures scaled down: nu ~ 5e-8, chi - 1 ~ 2e-7

// Periodic box [0, 2]: the tube's interface at x = 1.5 (left state on [0.5, 1.5]) and its mirror at
// x = 0.5; by t = 0.2 the two wave fans have not met. Returns L1(rho)/scale on [1, 2].
double sod_l1(int cells_per_unit, Riemann rs) {
  const int nx = 2 * cells_per_unit;
  SimConfig c = test::periodic_box(nx, 1, 1, 2.0, 1.0, 1.0);
  c.numerics.transport = false;
  c.numerics.collisional_loss = false;
  c.numerics.riemann = rs;
  c.numerics.cfl = 0.5;
  c.floors.nu_floor = 1e-14;
  Simulation sim(c);
  const Granular g = c.granular;
  sim.set_state([&](double x, double, double) {
    const bool left = x > 0.5 && x < 1.5;
    const double rho = (left ? 1.0 : 0.125) * kScale, p = (left ? 1.0 : 0.1) * kScale;
    PointState s;
    s.n = rho;
    s.T = p / (rho * g.chi(g.volume_fraction(rho)));
    return s;
  });
  const double t_end = 0.2;
  sim.advance_to(t_end);
  const test::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 5.0 / 3.0);
  const auto n = sim.primitive(PN);
  const double dx = 2.0 / nx;
  double l1 = 0.0;
  for (int i = nx / 2; i < nx; ++i) {
    const double x = (i + 0.5) * dx;
    l1 += std::fabs(n[i] / kScale - exact.sample((x - 1.5) / t_end).rho) * dx;
  }
  return l1;
}

}  // namespace

TEST(Sod, ExactStarState) {
  const test::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 5.0 / 3.0);
  EXPECT_NEAR(exact.p_star(), 0.29395, 1e-5);
  EXPECT_NEAR(exact.u_star(), 0.84119, 1e-5);
}

TEST(Sod, DensityErrorBoundedAndConvergingHll) {
  const double e100 = sod_l1(100, Riemann::hll), e200 = sod_l1(200, Riemann::hll), e400 = sod_l1(400, Riemann::hll);
  std::printf("Sod HLL L1(rho): %.4g %.4g %.4g\n", e100, e200, e400);
  EXPECT_LT(e200, 0.0045);  // stated bound at 200 cells per unit length
  EXPECT_LT(e200, 0.8 * e100);
  EXPECT_LT(e400, 0.8 * e200);
}

TEST(Sod, DensityErrorBoundedRusanov) {
  const double e200 = sod_l1(200, Riemann::rusanov);
  EXPECT_LT(e200, 0.0065);
}
