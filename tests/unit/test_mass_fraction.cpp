// The 1%-of-mass maximum (BD11 §IV) of the solver's fields, found on the device, equals the exact
// value from sorting the cells on the host (tests/unit/test_mass_percentile.cpp tries the search
// itself on adversarial data, on every backend).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "granhydro/driver/simulation.hpp"

using namespace granhydro;

TEST(MassFraction, EqualsTheSortedExactValue) {
  SimConfig c;
  c.grid = GridConfig{24, 1, 30, 24.0, 1.0, 30.0, true};
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  Simulation sim(c);
  unsigned s = 12345;
  auto rnd = [&s] {
    s = s * 1103515245u + 12345u;
    return double(s % 1000003u) / 1000003.0;
  };
  sim.set_state([&](double, double, double) {
    PointState p;
    p.n = 0.01 + rnd();
    p.T = 0.01 + rnd();
    p.u[0] = 3 * (rnd() - 0.5);
    p.u[2] = 5 * rnd() * rnd();
    return p;
  });
  const auto n = sim.primitive(PN), ux = sim.primitive(PVX), uy = sim.primitive(PVY), uz = sim.primitive(PVZ),
             cs = sim.primitive(PC);
  std::vector<size_t> order(n.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> ma(n.size());
  for (size_t i = 0; i < n.size(); ++i) ma[i] = std::sqrt(ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]) / cs[i];
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ma[a] > ma[b]; });
  const double total = std::accumulate(n.begin(), n.end(), 0.0);
  for (double fraction : {0.01, 0.1, 0.5}) {
    double m = 0, exact = 0;
    for (size_t i : order) {
      m += n[i];
      if (m >= fraction * total) {
        exact = ma[i];
        break;
      }
    }
    // one cell's own value, the one the sort picks (the same arithmetic on host and device)
    EXPECT_DOUBLE_EQ(sim.mass_fraction_max(CellQuantity::mach, fraction), exact) << fraction;
  }
}

// Edge cases of the refinement: every cell at the same Mach number (the answer is that value, the
// maximum), and a maximum cell that alone holds more than the fraction.
TEST(MassFraction, UniformFieldAndAHeavyMaximumAreExact) {
  SimConfig c;
  c.grid = GridConfig{16, 1, 16, 16.0, 1.0, 16.0, true};
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  Simulation sim(c);
  sim.set_state([](double, double, double) {
    PointState p;
    p.n = 0.3;
    p.T = 1.0;
    p.u[0] = 2.0;
    return p;
  });
  const double ma = sim.primitive(PVX)[0] / sim.primitive(PC)[0];
  EXPECT_DOUBLE_EQ(sim.mass_fraction_max(CellQuantity::mach, 0.01), ma);
  sim.set_state([](double x, double, double z) {
    PointState p;
    p.n = (x < 1 && z < 1) ? 1.0 : 0.001;  // one cell: 80% of the mass, moving fastest
    p.T = 1.0;
    p.u[0] = (x < 1 && z < 1) ? 5.0 : 0.1;
    return p;
  });
  const auto u = sim.primitive(PVX), cs = sim.primitive(PC);
  EXPECT_DOUBLE_EQ(sim.mass_fraction_max(CellQuantity::mach, 0.01), u[0] / cs[0]);
}
