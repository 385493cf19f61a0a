// The elastic hydrostatic layer (physics-brief §9.3) and smooth self-convergence (§9.6).
#include <gtest/gtest.h>

#include <cmath>

#include "granhydro/physics/hydrostatic.hpp"
#include "problems.hpp"

using namespace granhydro;

TEST(Hydrostatic, ElasticLayerSettlesOnTheExactProfile) {
  const SimConfig c = test::verification_config("hydrostatic_layer.toml");  // dz = 0.5, e = 1, no drive
  Simulation sim(c);
  const double m0 = sim.totals().mass;
  // The start is the exact profile at cell centres, not the discrete equilibrium: the difference
  // rings down (viscosity), its energy leaving T 5e-4 above T0, exponentially (~20x per 40 time units).
  sim.advance_to(c.run.t_end);
  const auto n = sim.primitive(PN), uz = sim.primitive(PVZ), T = sim.primitive(PT), p = sim.primitive(PP);
  const double T_end = T[0];
  const HydrostaticLayer exact = HydrostaticLayer::with_mass(c.granular, T_end, 1.0, kPi * 5.4 / 6.0);
  const Granular& g = c.granular;
  // nu at the first cell centre and through the layer, within 1%
  for (int k : {0, 2, 6, 10}) {
    const double nu = g.volume_fraction(n[k]), ref = exact.volume_fraction((k + 0.5) * 0.5);
    EXPECT_LT(std::fabs(nu - ref) / ref, 0.01) << "k = " << k << " nu " << nu << " exact " << ref;
  }
  // plate pressure (hydrostatic extrapolation of the first cell to z = 0) = weight of the column
  const double weight = sim.totals().mass * 1.0;  // per unit area (Lx = Ly = 1), g = 1
  EXPECT_LT(std::fabs(p[0] + 0.25 * n[0] - weight) / weight, 1e-3);
  double umax = 0.0;
  for (double u : uz) umax = std::fmax(umax, std::fabs(u));
  EXPECT_LT(umax, 1e-6);
  for (double t : T) EXPECT_NEAR(t, T_end, 1e-7);
  EXPECT_NEAR(T_end, 1.0, 1e-3);
  EXPECT_LT(std::fabs(sim.totals().mass - m0) / m0, 1e-13);
}

namespace {
// A smooth, damped, nonlinear wave in a periodic box (transport on, e = 0.7): u_x at t = 2.
std::vector<double> smooth_run(int nx) {
  const double L = 16.0, k = 2 * kPi / L;
  SimConfig c = test::periodic_box(nx, 1, 1, L, 1.0, 1.0);
  c.granular.e = 0.7;
  c.numerics.cfl = 0.3;
  Simulation sim(c);
  const Granular g = c.granular;
  sim.set_state([&](double x, double, double) {
    PointState s;
    s.n = g.number_density(0.2 * (1 + 0.2 * std::sin(k * x)));
    s.u[0] = 0.3 * std::cos(k * x);
    s.u[1] = 0.2 * std::sin(2 * k * x);
    s.T = 1.0 + 0.2 * std::cos(k * x);
    return s;
  });
  sim.advance_to(2.0);
  return sim.primitive(PVX);
}
// L1 difference of a fine solution (restricted by averaging pairs) and a coarse one.
double diff(const std::vector<double>& coarse, const std::vector<double>& fine) {
  double s = 0;
  for (size_t i = 0; i < coarse.size(); ++i) s += std::fabs(coarse[i] - 0.5 * (fine[2 * i] + fine[2 * i + 1]));
  return s / coarse.size();
}
}  // namespace

TEST(Convergence, SelfConvergenceSecondOrder) {
  const auto a = smooth_run(32), b = smooth_run(64), c = smooth_run(128);
  const double order = std::log2(diff(a, b) / diff(b, c));
  std::printf("self-convergence: differences %.3g %.3g, order %.2f\n", diff(a, b), diff(b, c), order);
  EXPECT_GE(order, 1.8);
}
