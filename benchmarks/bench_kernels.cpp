// Kernel microbenchmarks on a real state: BD11's layer (3D, 84 x 10 x 80 cells by default; pass
// --benchmark_filter as usual). A plain copy kernel over the same number of bytes per cell gives
// the achievable bandwidth, so each kernel's GB/s can be read as a fraction of it.
// bytes per cell are the minimum traffic (each array element read or written once).
#include <benchmark/benchmark.h>
#include <Kokkos_Core.hpp>

#include "granhydro/boundary/walls.hpp"
#include "granhydro/diagnostics/layer_diagnostics.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "granhydro/numerics/timestep.hpp"
#include "granhydro/numerics/update.hpp"
#include "stream_triad.hpp"

namespace {

using namespace granhydro;

// A shaken layer on grid g, 20 steps in from rest (collision-free, layer on the plate).
Simulation* shaken_layer(const GridConfig& g) {
  SimConfig c;
  c.grid = g;
  c.init.perturbation = 0.05;
  auto* s = new Simulation(c);
  s->advance_steps(20);
  return s;
}

// One shared state: BD11's layer in 3D.
Simulation& state() {
  static Simulation* sim = shaken_layer(GridConfig{84, 10, 80, 84.0, 10.0, 80.0, false});
  return *sim;
}

// BD11's quasi-2D box at Delta = sigma/2 (336 x 1 x 128 cells, 168 sigma x 64 sigma): the shape of
// the stripes runs, for the kernels whose cost depends on the active directions.
Simulation& slice_state() {
  static Simulation* sim = shaken_layer(GridConfig{336, 1, 128, 168.0, 1.0, 64.0, false});
  return *sim;
}

FluxParams flux_params(const Simulation& s) {
  const SimConfig& c = s.config();
  const WallRules walls = WallRules::of(c.walls, true);
  return FluxParams{c.granular, c.numerics.limiter, c.numerics.riemann, walls, true, s.plate().g_eff(s.time())};
}

void report(benchmark::State& st, long cells, double bytes_per_cell) {
  // printed as cells=<rate>/s and bytes=<rate>/s (SI prefixes)
  st.counters["cells"] = benchmark::Counter(double(cells), benchmark::Counter::kIsIterationInvariantRate);
  st.counters["bytes"] = benchmark::Counter(cells * bytes_per_cell, benchmark::Counter::kIsIterationInvariantRate);
}

// Achievable memory bandwidth: a copy of 2^range doubles (2^24 = 128 MiB per array, beyond any
// cache; the state's own arrays fit in L2/L3 on big CPUs, so the kernels can beat this number).
void BM_Copy(benchmark::State& st) {
  const long n = 1L << st.range(0);
  Kokkos::View<double*, ExecSpace::memory_space> a("a", n), b("b", n);
  Kokkos::deep_copy(b, 1.0);
  for (auto _ : st) {
    Kokkos::parallel_for(
        "copy", Policy(0, n), KOKKOS_LAMBDA(const long i) { a(i) = b(i); });
    Kokkos::fence();
  }
  report(st, n, 16.0);
}
BENCHMARK(BM_Copy)->Arg(24)->UseRealTime()->Unit(benchmark::kMicrosecond);

// STREAM's triad (stream_triad.hpp) on 2^range doubles.
void BM_Triad(benchmark::State& st) { stream_triad(st, 1L << st.range(0)); }
BENCHMARK(BM_Triad)->Arg(24)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_Primitives(benchmark::State& st) {
  Simulation& s = state();
  for (auto _ : st) {
    compute_primitives(s.fields(), s.config().granular, s.config().floors);
    Kokkos::fence();
  }
  report(st, s.grid().cells(), 8.0 * (kNCons + kNPrim));
}
BENCHMARK(BM_Primitives)->UseRealTime()->Unit(benchmark::kMicrosecond);

template <int D>
void BM_InviscidFlux(benchmark::State& st) {
  Simulation& s = state();
  const FluxParams p = flux_params(s);
  for (auto _ : st) {
    inviscid_flux(s.fields(), D, p);
    Kokkos::fence();
  }
  report(st, s.grid().cells(), 8.0 * (6 + kNCons));  // reads n, u, T, p; writes 5 fluxes
}
BENCHMARK(BM_InviscidFlux<0>)->Name("BM_InviscidFlux_x")->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InviscidFlux<1>)->Name("BM_InviscidFlux_y")->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InviscidFlux<2>)->Name("BM_InviscidFlux_z")->UseRealTime()->Unit(benchmark::kMicrosecond);

template <int D>
void BM_ViscousFlux(benchmark::State& st) {
  Simulation& s = state();
  const FluxParams p = flux_params(s);
  for (auto _ : st) {
    viscous_flux(s.fields(), D, p);
    Kokkos::fence();
  }
  report(st, s.grid().cells(), 8.0 * (7 + 2 * kNCons));  // reads u, T, mu, lambda, kappa; updates 5 fluxes
}
BENCHMARK(BM_ViscousFlux<0>)->Name("BM_ViscousFlux_x")->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ViscousFlux<2>)->Name("BM_ViscousFlux_z")->UseRealTime()->Unit(benchmark::kMicrosecond);

// One RKL2 stage (j >= 2, the common one) of the parabolic sub-step, on the viscous fluxes of the
// state: Y_0 = Y_{j-2} = U and tau = 0, so the stage rewrites the state with itself and the
// iterations see the same numbers.
void BM_Rkl2Stage(benchmark::State& st) {
  Simulation& s = state();
  const Fields& f = s.fields();
  FluxParams p = flux_params(s);
  p.add_to_inviscid = false;
  for (int d = 0; d < 3; ++d)
    if (s.grid().active(d)) viscous_flux(f, d, p);
  Kokkos::deep_copy(f.U0, f.U);
  Kokkos::deep_copy(f.Y_prev, f.U);
  Kokkos::deep_copy(f.M0, 0.0);
  for (auto _ : st) {
    benchmark::DoNotOptimize(rkl2_stage(f, 10, 5, 0.0, s.config().floors.T_floor));
    Kokkos::fence();
  }
  // reads U, Y0, Yp, M0 and 4 x 3 fluxes, 10 W read-modify-write; writes Yp
  report(st, s.grid().cells(), 8.0 * (4 * (kNCons - 1) + 12 + 2 * 10 + kNCons));
}
BENCHMARK(BM_Rkl2Stage)->UseRealTime()->Unit(benchmark::kMicrosecond);

// One whole RKL2 stage as the driver takes it, fused (range 1: numerics/parabolic_stage.cpp, the
// fluxes of each cell's faces in registers, the wall faces through F) or split (range 0: every
// face's viscous flux into F, then rkl2_stage), on the state of BM_Rkl2Stage (slice 0) or BD11's
// quasi-2D box (slice 1), with tau = 0.
void BM_ParabolicStage(benchmark::State& st) {
  Simulation& s = st.range(1) != 0 ? slice_state() : state();
  const Grid& g = s.grid();
  const Fields f(g, true, true);  // the state's arrays, with the fused stage's W_next
  Kokkos::deep_copy(f.U, s.fields().U);
  Kokkos::deep_copy(f.W, s.fields().W);
  FluxParams p = flux_params(s);
  p.add_to_inviscid = false;
  Kokkos::deep_copy(f.U0, f.U);
  Kokkos::deep_copy(f.Y_prev, f.U);
  Kokkos::deep_copy(f.M0, 0.0);
  rkl2_begin_primitives(f);  // once a half step: not timed
  Kokkos::View<double*, ExecSpace::memory_space> sums("sums", kRkl2StageSums);
  const bool fused = st.range(0) != 0;
  for (auto _ : st) {
    if (fused) {
      for (const int kf : {g.gz, g.gz + g.nz}) {  // the wall rows, as the driver computes them
        Box b = g.faces(2);
        b.k0 = kf;
        b.nk = 1;
        viscous_flux(f, 2, p, b);
      }
      parabolic_stage(f, p, 10, 5, 0.0, s.config().floors.T_floor, g.interior(),
                      DeviceSums<>(sums.data(), kRkl2StageSums));
    } else {
      for (int d = 0; d < 3; ++d)
        if (g.active(d)) viscous_flux(f, d, p);
      benchmark::DoNotOptimize(rkl2_stage(f, 10, 5, 0.0, s.config().floors.T_floor));
    }
    Kokkos::fence();
  }
  // fused: reads U (5), Y0, Yp, M0 (4 each) and W (12), writes Yp (5) and W_next (10); split: the
  // three face passes (7 + 2 x 5 each) and BM_Rkl2Stage's
  report(
      st, g.cells(),
      fused ? 8.0 * (5 + 3 * 4 + 12 + 5 + 10) : 8.0 * (3 * (7 + 2 * kNCons) + 4 * (kNCons - 1) + 12 + 2 * 10 + kNCons));
}
BENCHMARK(BM_ParabolicStage)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"fused", "slice"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_UpdateStage(benchmark::State& st) {
  Simulation& s = state();
  // a zero-length step: the same work, and the state does not change between iterations
  const StageParams p{0.0, 0.5, 0.5, s.plate().g_eff(s.time()), true};
  for (auto _ : st) {
    update_stage(s.fields(), p);
    Kokkos::fence();
  }
  report(st, s.grid().cells(), 8.0 * (3 * kNCons + 3 * kNCons + 2));  // U, U0 in, U out; 3 flux arrays; n, T
}
BENCHMARK(BM_UpdateStage)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_StepLimits(benchmark::State& st) {
  Simulation& s = state();
  for (auto _ : st) benchmark::DoNotOptimize(step_limits(s.fields(), true, true));
  report(st, s.grid().cells(), 8.0 * 8);
}
BENCHMARK(BM_StepLimits)->UseRealTime()->Unit(benchmark::kMicrosecond);

// The split step's limits (the default RKL2 path, twice a step): the transport limits from the faces.
void BM_StepLimitsSplit(benchmark::State& st) {
  Simulation& s = state();
  for (auto _ : st) benchmark::DoNotOptimize(step_limits(s.fields(), true, true, true));
  report(st, s.grid().cells(), 8.0 * 8);
}
BENCHMARK(BM_StepLimitsSplit)->UseRealTime()->Unit(benchmark::kMicrosecond);

// BD11's per-step layer statistics (three exact 1%-mass maxima, the |u_x| means, z_cm): the
// passes of diagnostics/mass_percentile.hpp; counter `passes` is how many reductions over the cells.
void BM_LayerDiagnostics(benchmark::State& st) {
  Simulation& s = state();
  StepDiagnostics d;
  for (auto _ : st) layer_diagnostics(s.fields(), s.config().granular, 0.01, d);
  report(st, s.grid().cells(), 8.0 * 6);  // n, u, c, p
}
BENCHMARK(BM_LayerDiagnostics)->UseRealTime()->Unit(benchmark::kMicrosecond);

// The same with the last call's answers as guesses (diagnostics/percentile_guess.hpp), as a run's
// steps search: the state does not change here, so every search after the first finds its answer
// at the guess's centre (a run's steps miss by as much as the statistics move).
void BM_LayerDiagnosticsGuessed(benchmark::State& st) {
  Simulation& s = state();
  StepDiagnostics d;
  LayerGuesses guesses;
  for (auto _ : st) layer_diagnostics(s.fields(), s.config().granular, 0.01, d, Communicator(), true, &guesses);
  report(st, s.grid().cells(), 8.0 * 6);
  st.counters["guess_hits"] = guesses.tried > 0 ? double(guesses.hits) / double(guesses.tried) : 0.0;
}
BENCHMARK(BM_LayerDiagnosticsGuessed)->UseRealTime()->Unit(benchmark::kMicrosecond);

// One quantity alone (the 1%-mass Mach number), for comparison.
void BM_MassFractionMach(benchmark::State& st) {
  Simulation& s = state();
  for (auto _ : st) benchmark::DoNotOptimize(mass_fraction_maximum(s.fields(), CellQuantity::mach, 0.01));
  report(st, s.grid().cells(), 8.0 * 5);  // n, u, c
}
BENCHMARK(BM_MassFractionMach)->UseRealTime()->Unit(benchmark::kMicrosecond);

// A whole RK2 step (both stages, boundaries, dt): the number runs report as cell-updates/s.
void BM_FullStep(benchmark::State& st) {
  Simulation& s = state();
  for (auto _ : st) s.step();
  report(st, s.grid().cells(), 0.0);
}
BENCHMARK(BM_FullStep)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
