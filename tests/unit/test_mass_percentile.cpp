// The exact mass-weighted percentile (diagnostics/mass_percentile.hpp) equals a brute-force sort of
// every cell on the host, bit for bit, on every execution space built (the default one and
// Serial): random values and masses on small and large boxes (so the gather runs alone, after one
// histogram level and after several), ties, a value repeated across the bracket, all the mass in
// one cell, cells without mass, fractions 0 and 1, no mass at all; the same with guesses from a
// last search, good and bad; and BD11's layer statistics (diagnostics/layer_diagnostics.hpp)
// against their host definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "granhydro/diagnostics/cell_quantities.hpp"
#include "granhydro/diagnostics/layer_diagnostics.hpp"
#include "granhydro/diagnostics/mass_percentile.hpp"
#include "granhydro/driver/simulation.hpp"

using namespace granhydro;

namespace {

// The definition, by sorting: the largest value q_c of a cell with mass such that the cells with
// q >= q_c hold at least fraction x the total mass.
double host_percentile(const std::vector<double>& q, const std::vector<double>& m, double fraction) {
  std::vector<std::pair<double, double>> c;
  double total = 0;
  for (size_t i = 0; i < q.size(); ++i)
    if (m[i] > 0) {
      c.push_back({q[i], m[i]});
      total += m[i];
    }
  if (c.empty()) return 0.0;
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second > b.second);
  });
  if (fraction <= 0) return c.front().first;
  if (fraction >= 1) return c.back().first;
  double cum = 0;
  for (const auto& x : c) {
    cum += x.second;
    if (cum >= fraction * total) return x.first;
  }
  return c.back().first;
}

// Two quantities per cell from device views (so two brackets that finish at different levels), and
// the mass as the evaluator's sum, over an nx x nz box (index k nx + i).
template <class Space>
struct ViewValues {
  static constexpr int kQuantities = 2, kSums = 1;
  using View = Kokkos::View<double*, typename Space::memory_space>;
  View a, b, m;
  int nx;
  KOKKOS_INLINE_FUNCTION double mass(int k, int, int i) const { return m(k * nx + i); }
  KOKKOS_INLINE_FUNCTION void values(int k, int, int i, double* q) const {
    q[0] = a(k * nx + i);
    q[1] = b(k * nx + i);
  }
  KOKKOS_INLINE_FUNCTION void sums(int k, int, int i, double* s) const { s[0] += m(k * nx + i); }
};

template <class Space>
typename ViewValues<Space>::View to_device(const std::vector<double>& v, const char* name) {
  typename ViewValues<Space>::View d(std::string(name), v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(d, h);
  return d;
}

struct Case {
  std::vector<double> a, b, m;
  int nx = 1, nz = 1;
};

// guesses: the last search's (diagnostics/percentile_guess.hpp), tried first and updated; none by default.
template <class Space>
MassPercentiles<2, 1> device_percentiles(const Case& c, double fraction, PercentileGuesses<2>* guesses = nullptr) {
  const ViewValues<Space> e{to_device<Space>(c.a, "a"), to_device<Space>(c.b, "b"), to_device<Space>(c.m, "m"), c.nx};
  return mass_fraction_maxima<Space>(e, Box{0, 0, 0, c.nx, 1, c.nz}, fraction, Communicator(), guesses);
}

// Random values (a: uniform, b: heavy-tailed, like Ma over a layer and its gas) and masses spread
// over 6 decades, a tenth of the cells without mass.
Case random_case(int nx, int nz, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 2.0);
  Case c;
  c.nx = nx;
  c.nz = nz;
  for (int i = 0; i < nx * nz; ++i) {
    c.a.push_back(u(rng) * 20.0);
    c.b.push_back(std::exp(g(rng)));
    c.m.push_back(u(rng) < 0.1 ? 0.0 : std::pow(10.0, -6.0 * u(rng)));
  }
  return c;
}

constexpr double kFractions[] = {0.0, 1e-5, 1e-3, 0.01, 0.1, 0.5, 0.9, 0.999999, 1.0};

template <class Space>
void expect_exact(const Case& c, const char* what) {
  for (const double f : kFractions) {
    const auto r = device_percentiles<Space>(c, f);
    EXPECT_EQ(r.value[0], host_percentile(c.a, c.m, f)) << what << ", fraction " << f;
    EXPECT_EQ(r.value[1], host_percentile(c.b, c.m, f)) << what << ", fraction " << f;
  }
}

}  // namespace

template <class Space>
class MassPercentile : public ::testing::Test {};

using Spaces = ::testing::Types<Kokkos::DefaultExecutionSpace
#if defined(KOKKOS_ENABLE_SERIAL)
                                ,
                                Kokkos::Serial
#endif
                                >;
TYPED_TEST_SUITE(MassPercentile, Spaces);

TYPED_TEST(MassPercentile, RandomFieldsEqualTheHostSortExactly) {
  using Space = TypeParam;
  // 40 cells: gathered at once; 168 x 160 (BD11's quasi-2D grid at Delta = sigma): one histogram
  // level; 400 x 500: two or more
  const int sizes[][2] = {{1, 1}, {8, 5}, {168, 160}, {400, 500}};
  unsigned seed = 1;
  for (const auto& s : sizes) {
    const Case c = random_case(s[0], s[1], seed++);
    expect_exact<Space>(c, "random");
    const auto r = device_percentiles<Space>(c, 0.01);
    double total = 0;
    for (double m : c.m) total += m;
    EXPECT_NEAR(r.mass, total, 1e-12 * total);
    EXPECT_NEAR(r.sums[0], total, 1e-12 * total);
    if (s[0] * s[1] > 100000) {
      EXPECT_GE(r.passes, 4) << "a large box refines more than one level";
    }
    if (s[0] * s[1] > 1 && s[0] * s[1] <= 512) {
      EXPECT_EQ(r.passes, 2) << "a small box is gathered at once";
    }
  }
}

TYPED_TEST(MassPercentile, TiesAndAValueRepeatedAcrossTheBracket) {
  using Space = TypeParam;
  // every cell the same value: the range pass alone answers
  Case same;
  same.nx = 200;
  same.nz = 200;
  same.a.assign(40000, 0.75);
  same.b.assign(40000, 3.0);
  same.m.assign(40000, 1.0);
  expect_exact<Space>(same, "one value");
  EXPECT_EQ(device_percentiles<Space>(same, 0.01).passes, 1);

  // 5000 cells share the value 0.5 and straddle the 1% point, far more than one gather holds:
  // refinement must close on the tie, not gather it
  Case tie = random_case(200, 200, 7);
  const size_t cells = tie.a.size();
  for (size_t i = 0; i < cells; ++i) {
    tie.m[i] = 1.0;
    tie.a[i] = i < 200 ? 1.0 + 1e-3 * double(i) : (i < 5200 ? 0.5 : 0.4 * double(i) / double(cells));
  }
  expect_exact<Space>(tie, "repeated value");
  const auto r = device_percentiles<Space>(tie, 0.01);  // 400 of 40000: 200 above, the tie crosses
  EXPECT_EQ(r.value[0], 0.5);
  EXPECT_LE(r.passes, 4);

  // integer masses, so the mass from the top meets fraction x total exactly: ">=" decides
  Case steps;
  steps.nx = 100;
  for (int i = 0; i < 100; ++i) {
    steps.a.push_back(double(100 - i));  // 100, 99, ..., 1
    steps.b.push_back(double(i % 10));   // ten values, ten cells each
    steps.m.push_back(1.0);
  }
  EXPECT_EQ(device_percentiles<Space>(steps, 0.01).value[0], 100.0);  // one cell holds 1%
  EXPECT_EQ(device_percentiles<Space>(steps, 0.015).value[0], 99.0);  // two are needed
  EXPECT_EQ(device_percentiles<Space>(steps, 0.10).value[1], 9.0);    // the ten 9s hold exactly 10%
  EXPECT_EQ(device_percentiles<Space>(steps, 0.1000001).value[1], 8.0);
  expect_exact<Space>(steps, "integer masses");
}

TYPED_TEST(MassPercentile, OneCellAllTheMassZeroMassCellsAndNoMass) {
  using Space = TypeParam;
  Case one = random_case(168, 160, 3);
  for (double& m : one.m) m = 0.0;
  one.m[12345] = 2.5;  // every fraction is this cell's value
  expect_exact<Space>(one, "one cell");
  for (const double f : kFractions) {
    const auto r = device_percentiles<Space>(one, f);
    EXPECT_EQ(r.value[0], one.a[12345]) << f;
    EXPECT_EQ(r.value[1], one.b[12345]) << f;
  }
  // a cell without mass holds the largest and the smallest value: fractions 0 and 1 ignore it
  Case edges = random_case(168, 160, 4);
  edges.a[7] = 1e6;
  edges.a[8] = -1e6;
  edges.m[7] = edges.m[8] = 0.0;
  EXPECT_LT(device_percentiles<Space>(edges, 0.0).value[0], 20.0);
  EXPECT_GE(device_percentiles<Space>(edges, 1.0).value[0], 0.0);
  expect_exact<Space>(edges, "massless extremes");
  // no mass at all: 0
  Case none = random_case(20, 20, 5);
  for (double& m : none.m) m = 0.0;
  for (const double f : kFractions) {
    const auto r = device_percentiles<Space>(none, f);
    EXPECT_EQ(r.value[0], 0.0);
    EXPECT_EQ(r.value[1], 0.0);
    EXPECT_EQ(r.mass, 0.0);
  }
}

// With guesses (diagnostics/percentile_guess.hpp) the answer is the host sort's still, whatever the
// guess: centred on the answer, narrow or holding more cells than a gather takes, missing above or
// below, of width 0 on a tie, and over a run of fields that drift, as a run's steps do; a guess
// that holds the answer and few cells takes the search to two passes.
TYPED_TEST(MassPercentile, GuessesChangeThePassesNotTheAnswer) {
  using Space = TypeParam;
  const Case c = random_case(400, 500, 11);  // 2e5 cells: two histogram levels without a guess
  for (const double f : {1e-3, 0.01, 0.5}) {
    const double a = host_percentile(c.a, c.m, f), b = host_percentile(c.b, c.m, f);
    const auto plain = device_percentiles<Space>(c, f);
    // (centre offset, half width) for a and b, in units of the uniform a's spacing of 1e-4
    // between neighbouring values (2e5 values over [0, 20]): a hit with few cells, a hit with too
    // many for a gather, misses above and below, and a zero width off every value
    const double tries[][2] = {{0, 5}, {3, 4}, {0, 1e4}, {-50, 10}, {50, 10}, {0.3, 0}};
    for (const auto& t : tries) {
      PercentileGuesses<2> g;
      g.centre[0] = a + t[0] * 1e-4;
      g.half_width[0] = t[1] * 1e-4;
      g.centre[1] = b * (1 + t[0] * 1e-4);
      g.half_width[1] = b * t[1] * 1e-4;
      const auto r = device_percentiles<Space>(c, f, &g);
      EXPECT_EQ(r.value[0], a) << "fraction " << f << ", guess " << t[0] << " +- " << t[1];
      EXPECT_EQ(r.value[1], b) << "fraction " << f << ", guess " << t[0] << " +- " << t[1];
      EXPECT_EQ(g.tried, 2);
      const bool inside = std::fabs(t[0]) <= t[1];
      if (inside && t[1] <= 5) {
        EXPECT_EQ(g.hits, 2) << "the answer lies inside both guesses";
        EXPECT_EQ(r.passes, 2) << "range and gather";
      }
      if (!inside) {
        EXPECT_EQ(g.hits, 0);
        EXPECT_EQ(r.passes, plain.passes) << "a miss searches as without a guess";
      }
      if (t[1] >= 1e4) {
        EXPECT_GT(r.passes, 2) << "too many cells to gather: refined";
      }
      EXPECT_EQ(g.answer[0], a);
      EXPECT_GE(g.half_width[0], 0.0) << "the next guess";
    }
  }
  // A guess whose bracket, far wider below than the answer is above its top, holds more cells than
  // a gather takes, and a heavy cell just above its top: that cell's mass is in the mass above the
  // bracket, and the histogram must not bin it again (q - lo <= hi - lo rounds true for it).
  {
    Case top = random_case(400, 500, 12);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3.0, 1.0);
    for (size_t i = 0; i < top.a.size(); ++i) {
      top.a[i] = u(rng);
      top.m[i] = 1.0;
    }
    PercentileGuesses<2> g;
    g.centre[0] = -1.0;
    g.half_width[0] = 1.999;
    const double ghi = g.centre[0] + g.half_width[0], glo = g.centre[0] - g.half_width[0];
    top.a[0] = std::nextafter(ghi, 2.0);
    top.m[0] = 0.004 * double(top.a.size());
    ASSERT_EQ(top.a[0] - glo, ghi - glo) << "the case needs the rounding it guards against";
    const auto r = device_percentiles<Space>(top, 0.01, &g);
    EXPECT_EQ(g.hits, 1);
    EXPECT_GT(r.passes, 2) << "refined from the guess";
    EXPECT_EQ(r.value[0], host_percentile(top.a, top.m, 0.01));
  }
  // a tie across the answer, guessed with width 0: answered by the range pass and no gather
  Case tie = random_case(200, 200, 7);
  for (size_t i = 0; i < tie.a.size(); ++i) {
    tie.m[i] = 1.0;
    tie.a[i] = i < 200 ? 1.0 + 1e-3 * double(i) : (i < 5200 ? 0.5 : 0.4 * double(i) / double(tie.a.size()));
  }
  PercentileGuesses<2> g;
  g.centre[0] = 0.5;
  g.half_width[0] = 0.0;
  const auto r = device_percentiles<Space>(tie, 0.01, &g);
  EXPECT_EQ(r.value[0], 0.5);
  EXPECT_EQ(r.value[1], host_percentile(tie.b, tie.m, 0.01));
  EXPECT_EQ(g.hits, 1);
  // Fields that drift by a steady step, each searched with the last one's guess: every answer is
  // the host sort's, once the change is known (the third search on) every guess holds it, and the
  // searches take two passes but where a guess held too many cells (the heavy tail's, once).
  PercentileGuesses<2> run;
  Case d = random_case(168, 160, 21);
  int refined = 0;
  for (int step = 0; step < 12; ++step) {
    for (size_t i = 0; i < d.a.size(); ++i) {
      d.a[i] += 0.01;
      d.b[i] *= 1.001;
    }
    const long hits = run.hits;
    const auto q = device_percentiles<Space>(d, 0.01, &run);
    EXPECT_EQ(q.value[0], host_percentile(d.a, d.m, 0.01)) << "step " << step;
    EXPECT_EQ(q.value[1], host_percentile(d.b, d.m, 0.01)) << "step " << step;
    if (step >= 2) {
      EXPECT_EQ(run.hits - hits, 2) << "step " << step;
      EXPECT_LE(q.passes, 3) << "step " << step;
      refined += q.passes - 2;
    }
  }
  EXPECT_LE(refined, 1) << "a guess too wide is not tried again";
}

// The solver's own statistics, on a random state of a walled quasi-2D box: the three 1%-mass maxima
// equal the host sort of the same per-cell functions, the means their sums, on each space.
TYPED_TEST(MassPercentile, LayerStatisticsEqualTheirHostDefinitions) {
  using Space = TypeParam;
  if (!Kokkos::SpaceAccessibility<Space, ExecSpace::memory_space>::accessible) GTEST_SKIP();
  SimConfig c;
  c.grid = GridConfig{48, 1, 40, 48.0, 1.0, 40.0, false};
  Simulation sim(c);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sim.set_state([&](double, double, double z) {
    PointState p;
    p.n = z < 10 ? 0.3 + 0.6 * u(rng) : 1e-4 * u(rng) + 1e-6;  // a layer under a dilute gas
    p.T = 0.01 + u(rng);
    p.u[0] = 4 * (u(rng) - 0.5);
    p.u[2] = 6 * (u(rng) - 0.5);
    return p;
  });
  const Fields& f = sim.fields();
  const Grid& gr = f.grid;
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.W);
  std::vector<double> ma, dpdz, dpdx, n;
  double m = 0, nux = 0, nz = 0, layer = 0, layer_ux = 0;
  const double n_layer = Granular(c.granular).number_density(kLayerNu);
  for (int k = gr.gz; k < gr.gz + gr.nz; ++k)
    for (int i = gr.gx; i < gr.gx + gr.nx; ++i) {
      ma.push_back(mach_number(W, k, 0, i));
      dpdz.push_back(std::fabs(pressure_gradient<2>(W, k, 0, i, 1.0 / gr.dz)));
      dpdx.push_back(std::fabs(pressure_gradient<0>(W, k, 0, i, 1.0 / gr.dx)));
      n.push_back(W(PN, k, 0, i));
      m += n.back();
      nux += n.back() * std::fabs(W(PVX, k, 0, i));
      nz += n.back() * (k - gr.gz + 0.5) * gr.dz;
      if (n.back() >= n_layer) {
        layer += 1;
        layer_ux += std::fabs(W(PVX, k, 0, i));
      }
    }
  LayerGuesses guesses;  // the second and third searches start from the one before's answers
  for (const double fr : {0.01, 0.2, 0.01}) {
    StepDiagnostics d;
    layer_diagnostics<Space>(f, c.granular, fr, d, Communicator(), true, &guesses);
    EXPECT_DOUBLE_EQ(d.ma_1pct, host_percentile(ma, n, fr));
    EXPECT_DOUBLE_EQ(d.dpdz_1pct, host_percentile(dpdz, n, fr));
    EXPECT_DOUBLE_EQ(d.dpdx_1pct, host_percentile(dpdx, n, fr));
    EXPECT_NEAR(d.ux_mass, nux / m, 1e-13);
    EXPECT_NEAR(d.z_cm, nz / m, 1e-12);
    EXPECT_EQ(d.layer_cells, layer);
    EXPECT_EQ(layer, 48.0 * 10) << "the layer is the ten dense rows";
    EXPECT_NEAR(d.ux_layer, layer_ux / layer, 1e-13);
    // and the single-quantity entry point agrees
    EXPECT_EQ(mass_fraction_maximum(f, CellQuantity::mach, fr), d.ma_1pct);
    // The plate row's share of the mass at or above the statistic, by its host definition.
    double above = 0, wall = 0;
    for (size_t q = 0; q < ma.size(); ++q)
      if (ma[q] >= d.ma_1pct) {
        above += n[q];
        wall += q < size_t(gr.nx) ? n[q] : 0.0;  // the first nx cells are the plate's row
      }
    EXPECT_NEAR(d.ma_1pct_wall_share, wall / above, 1e-14) << "fraction " << fr;
  }
}

// A cold, fast cell at the plate holding over 1% of the mass sets the 1%-mass Mach number alone:
// its row's share of the selected mass is 1. Moved one row up it is 0.
TYPED_TEST(MassPercentile, AColdCellAtThePlateIsFlaggedAsSettingMaMax) {
  using Space = TypeParam;
  if (!Kokkos::SpaceAccessibility<Space, ExecSpace::memory_space>::accessible) GTEST_SKIP();
  for (const double z_cold : {0.5, 1.5}) {
    SimConfig c;
    c.grid = GridConfig{8, 1, 20, 8.0, 1.0, 20.0, false};
    Simulation sim(c);
    sim.set_state([&](double x, double, double z) {
      PointState p;
      p.n = 0.5;
      p.T = 1.0;
      if (std::fabs(z - z_cold) < 0.1 && x < 1.0) {
        p.T = 1e-4;  // Mach ~ 30
        p.u[2] = 1.0;
      }
      return p;
    });
    StepDiagnostics d;
    layer_diagnostics<Space>(sim.fields(), c.granular, 0.005, d);
    EXPECT_GT(d.ma_1pct, 10.0);  // the other cells are at rest
    EXPECT_DOUBLE_EQ(d.ma_1pct_wall_share, z_cold < 1.0 ? 1.0 : 0.0) << "cold cell at z = " << z_cold;
  }
}
