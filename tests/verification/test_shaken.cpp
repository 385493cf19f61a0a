// The shaken layer of BD11 (Gamma = 2.2, f* = 0.25, H = 5.4, e = 0.7): a 1D column for 20 cycles
// and the quasi-2D 168 x 160 box at Delta = sigma for 10 cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "problems.hpp"

using namespace granhydro;

TEST(Shaken, ColumnLeavesAndHitsThePlateEveryCycleFor20Cycles) {
  Simulation sim(test::verification_config("shaken_column.toml"));  // dz = sigma/2
  const double P = sim.plate().period(), weight = 5.4;              // H particles per unit area, g = 1
  constexpr int kSamples = 40;
  for (int cycle = 0; cycle < 20; ++cycle) {
    double p_min = 1e300, p_max = 0, ma_max = 0, z_max = 0;
    for (int s = 1; s <= kSamples; ++s) {
      sim.advance_to((cycle + double(s) / kSamples) * P);
      const auto p = sim.primitive(PP), n = sim.primitive(PN);
      // plate pressure from the first cell, relative to the layer's weight
      p_min = std::fmin(p_min, p[0] / weight);
      p_max = std::fmax(p_max, p[0] / weight);
      ma_max = std::fmax(ma_max, sim.mass_fraction_max(CellQuantity::mach));
      double m = 0, zm = 0;
      for (size_t k = 0; k < n.size(); ++k) {
        m += n[k];
        zm += n[k] * (k + 0.5) * 0.5;
      }
      z_max = std::fmax(z_max, zm / m);
    }
    std::printf(
        "cycle %2d: plate pressure/weight in [%.3g, %.3g], max centre of mass %.2f, Ma(1%% mass) %.2f, "
        "steps %ld\n",
        cycle, p_min, p_max, z_max, ma_max, sim.steps());
    std::fflush(stdout);
    EXPECT_LT(p_min, 0.05) << "the layer did not leave the plate in cycle " << cycle;
    EXPECT_GT(p_max, 1.0) << "the layer did not land in cycle " << cycle;
    EXPECT_GT(z_max, 5.0) << "cycle " << cycle;
    EXPECT_GT(ma_max, 1.0) << "no supersonic impact in cycle " << cycle;
  }
  const Totals t = sim.totals();
  EXPECT_TRUE(std::isfinite(t.energy));
  // the floors add mass as dilute gas rains onto the layer; it must stay a small fraction
  EXPECT_LT(sim.counters().mass_added / 5.4, 0.02);
}

TEST(Shaken, ImpactIsSupersonicJustAboveTheCompressedLayer) {
  // At the first collision the largest Mach number relative to the plate sits in material just
  // above the dense, plate-bound layer: locate it at the sample of largest 1%-mass Mach number.
  Simulation sim(test::verification_config("shaken_column.toml"));
  const double P = sim.plate().period();
  double best = 0, z_best = 0, z_dense = 0;
  for (int s = 1; s <= 60; ++s) {
    sim.advance_to((0.7 + 0.6 * s / 60.0) * P);
    const double ma = sim.mass_fraction_max(CellQuantity::mach);
    if (ma <= best) continue;
    best = ma;
    const auto n = sim.primitive(PN), u = sim.primitive(PVZ), c = sim.primitive(PC);
    const Granular g = SimConfig{}.granular;
    int k_dense = 0;  // top of the part of the layer at nu > 0.3, counted from the plate
    while (k_dense + 1 < int(n.size()) && g.volume_fraction(n[k_dense + 1]) > 0.3) ++k_dense;
    int k_ma = 0;  // the densest supersonic cell (ignores the dilute gas far above)
    double n_ma = 0;
    for (size_t k = 0; k < n.size(); ++k)
      if (std::fabs(u[k]) / c[k] > 1.0 && n[k] > n_ma) {
        n_ma = n[k];
        k_ma = int(k);
      }
    z_best = (k_ma + 0.5) * 0.5;
    z_dense = (k_dense + 0.5) * 0.5;
  }
  std::printf("largest 1%%-mass Ma %.2f; densest supersonic cell at z = %.2f, dense layer top at z = %.2f\n", best,
              z_best, z_dense);
  EXPECT_GT(best, 1.0);
  EXPECT_GT(z_best, z_dense);
  EXPECT_LT(z_best, z_dense + 10.0);
}
