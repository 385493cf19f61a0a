// Full-step throughput, and the hot kernels, on the grids a GPU is judged by (issue 8): BD11's 3D
// box (336 x 20 x 320) and 256^3, both with BD11's physics (configs/paper/f025_3d.toml) at its
// spacing (Delta = sigma/2). bench_kernels.cpp measures the kernels on a small cached state; a GPU
// needs ~1e7 cells to fill, so here every grid gets its own state.
//
//   granhydro_step_bench [--config=FILE] [--grid=NXxNYxNZ[,NXxNYxNZ...]] [--steps=40] [--warmup=5]
//                        [--kernels=1] [Google Benchmark flags, e.g. --benchmark_format=json]
//
// BM_Step/<grid>: exactly --steps whole RK2 steps (both stages, transport, boundaries, dt, the
// diagnostics a run computes), after --warmup untimed ones; counter `cells` is cell-updates/s and
// `s_<group>` the seconds per step of each group of the kernel table that `granhydro run` prints,
// `guess_hits` the share of the layer statistics' searches that found the answer near the last one.
// BM_<kernel>/<grid> (with --kernels=1): one kernel per iteration, counters `cells` (cells/s) and
// `bytes` (the minimum traffic, as in bench_kernels.cpp) for its fraction of the copy bandwidth.
#include <benchmark/benchmark.h>
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "granhydro/boundary/box_ghosts.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "granhydro/numerics/timestep.hpp"
#include "granhydro/numerics/update.hpp"
#include "granhydro/version_info.hpp"
#include "stream_triad.hpp"

#ifndef GRANHYDRO_STEP_BENCH_CONFIG
#define GRANHYDRO_STEP_BENCH_CONFIG "configs/paper/f025_3d.toml"
#endif

namespace {

using namespace granhydro;

// One grid: the config's physics and spacing on nx x ny x nz cells, set up on first use.
struct GridCase {
  SimConfig cfg;
  std::string name;  // "336x20x320"
  long warmup = 0;
  std::unique_ptr<Simulation> sim;

  Simulation& get() {
    if (!sim) {
      sim = std::make_unique<Simulation>(cfg);
      sim->set_per_step_diagnostics(true);  // as `granhydro run` does on a driven plate
      sim->advance_steps(warmup);
      sim->kernel_times().clear();
    }
    return *sim;
  }
};

void report(benchmark::State& st, long cells, double bytes_per_cell) {
  st.counters["cells"] = benchmark::Counter(double(cells), benchmark::Counter::kIsIterationInvariantRate);
  if (bytes_per_cell > 0)
    st.counters["bytes"] = benchmark::Counter(cells * bytes_per_cell, benchmark::Counter::kIsIterationInvariantRate);
}

FluxParams flux_params(const Simulation& s) {
  const SimConfig& c = s.config();
  const bool z_walls = !c.grid.periodic_z;
  const WallRules walls = WallRules::of(c.walls, z_walls);
  return FluxParams{c.granular, c.numerics.limiter, c.numerics.riemann, walls, z_walls, s.plate().g_eff(s.time())};
}

void register_grid(GridCase* gc, long steps, bool kernels) {
  const std::string& g = gc->name;
  benchmark::RegisterBenchmark(
      ("BM_Step/" + g).c_str(),
      [gc](benchmark::State& st) {
        Simulation& s = gc->get();
        s.kernel_times().clear();
        double stages = 0;
        for (auto _ : st) {
          s.step();
          stages += s.last_step().sts_stages;
        }
        report(st, s.grid().cells(), 0.0);
        // RKL2 stages a step (both half steps; 0 when explicit)
        st.counters["stages"] = benchmark::Counter(stages / double(st.iterations()));
        // the layer statistics' searches that found the answer where the last one was
        const auto& guesses = s.layer_guesses();
        st.counters["guess_hits"] =
            benchmark::Counter(guesses.tried > 0 ? double(guesses.hits) / double(guesses.tried) : 0.0);
        for (const auto& kv : s.kernel_times().seconds())
          st.counters["s_" + kv.first] = benchmark::Counter(kv.second / double(st.iterations()));
        st.SetLabel(std::to_string(s.grid().cells()) + " cells");
      })
      ->Iterations(steps)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  if (!kernels) return;

  // The kernels, with the bytes-per-cell model of bench_kernels.cpp (each element once).
  auto kernel = [gc, &g](const char* name, double bytes_per_cell, auto body) {
    benchmark::RegisterBenchmark((std::string(name) + "/" + g).c_str(),
                                 [gc, bytes_per_cell, body](benchmark::State& st) {
                                   Simulation& s = gc->get();
                                   for (auto _ : st) {
                                     body(s);
                                     Kokkos::fence();
                                   }
                                   report(st, s.grid().cells(), bytes_per_cell);
                                 })
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
  };
  kernel("BM_Primitives", 8.0 * (int(kNCons) + int(kNPrim)),
         [](Simulation& s) { compute_primitives(s.fields(), s.config().granular, s.config().floors); });
  const char* inviscid[3] = {"BM_InviscidFlux_x", "BM_InviscidFlux_y", "BM_InviscidFlux_z"};
  const char* viscous[3] = {"BM_ViscousFlux_x", "BM_ViscousFlux_y", "BM_ViscousFlux_z"};
  for (int d = 0; d < 3; ++d) {
    const GridConfig& c = gc->cfg.grid;
    if ((d == 0 ? c.nx : d == 1 ? c.ny : c.nz) < 2) continue;
    kernel(inviscid[d], 8.0 * (6 + kNCons), [d](Simulation& s) { inviscid_flux(s.fields(), d, flux_params(s)); });
    kernel(viscous[d], 8.0 * (7 + 2 * kNCons), [d](Simulation& s) { viscous_flux(s.fields(), d, flux_params(s)); });
  }
  kernel("BM_UpdateStage", 8.0 * (3 * kNCons + 3 * kNCons + 2), [](Simulation& s) {
    // a zero-length step: the same work, and the state does not change between iterations
    update_stage(s.fields(), StageParams{0.0, 0.5, 0.5, s.plate().g_eff(s.time()), true});
  });
  // One RKL2 stage (j >= 2) of the state with itself: tau = 0 and Y_0 = Y_{j-2} = U, set once, so
  // every iteration sees the same numbers (bench_kernels.cpp's BM_Rkl2Stage).
  benchmark::RegisterBenchmark(("BM_Rkl2Stage/" + g).c_str(),
                               [gc](benchmark::State& st) {
                                 Simulation& s = gc->get();
                                 const Fields& f = s.fields();
                                 if (!f.Y_prev.is_allocated()) {
                                   st.SkipWithError("no RKL2 arrays (numerics.parabolic = explicit)");
                                   return;
                                 }
                                 Kokkos::deep_copy(f.U0, f.U);
                                 Kokkos::deep_copy(f.Y_prev, f.U);
                                 for (auto _ : st) {
                                   benchmark::DoNotOptimize(rkl2_stage(f, 10, 5, 0.0, s.config().floors.T_floor));
                                   Kokkos::fence();
                                 }
                                 report(st, s.grid().cells(), 8.0 * (4 * (kNCons - 1) + 12 + 2 * 10 + kNCons));
                               })
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
  // Every ghost of the box in one launch (boundary/box_ghosts.hpp): bytes are each ghost's
  // primitives written and its source's read, per interior cell.
  {
    const GridConfig& c = gc->cfg.grid;
    const Grid gr = Grid::make(c.nx, c.ny, c.nz, c.Lx, c.Ly, c.Lz);
    const double ghosts = double(gr.NX()) * gr.NY() * gr.NZ() - double(gr.cells());
    kernel("BM_BoxGhosts", 8.0 * 2 * kNPrim * ghosts / double(gr.cells()), [](Simulation& s) {
      fill_box_ghosts(s.fields().W, s.grid(), s.config().grid.periodic_z, s.config().walls, s.plate().g_eff(s.time()));
    });
  }
  kernel("BM_StepLimits", 8.0 * 8,
         [](Simulation& s) { benchmark::DoNotOptimize(step_limits(s.fields(), true, true)); });
}

// STREAM's triad in the same run (stream_triad.hpp).
void triad(benchmark::State& st) { stream_triad(st, 1L << 24); }

bool take(const std::string& arg, const char* key, std::string& value) {
  const std::string k = std::string("--") + key + "=";
  if (arg.rfind(k, 0) != 0) return false;
  value = arg.substr(k.size());
  return true;
}

int usage(const std::string& msg) {
  std::fprintf(stderr,
               "granhydro_step_bench: %s\n  usage: granhydro_step_bench [--config=FILE] "
               "[--grid=NXxNYxNZ,...] [--steps=N] [--warmup=N] [--kernels=0|1] [benchmark flags]\n",
               msg.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);  // takes Kokkos's own --kokkos-* flags out of argv
  std::string config = GRANHYDRO_STEP_BENCH_CONFIG, grids = "336x20x320,256x256x256", v;
  long steps = 40, warmup = 5;
  bool kernels = true;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (take(a, "config", v))
      config = v;
    else if (take(a, "grid", v))
      grids = v;
    else if (take(a, "steps", v))
      steps = std::atol(v.c_str());
    else if (take(a, "warmup", v))
      warmup = std::atol(v.c_str());
    else if (take(a, "kernels", v))
      kernels = v != "0";
    else
      rest.push_back(argv[i]);
  }
  if (steps < 1 || warmup < 0) return usage("--steps must be >= 1 and --warmup >= 0");
  int bargc = int(rest.size());
  std::deque<GridCase> cases;  // destroyed before Kokkos is finalised
  try {
    const SimConfig base = parse_config_file(config);
    size_t start = 0;
    while (start <= grids.size()) {
      const size_t end = std::min(grids.find(',', start), grids.size());
      const std::string spec = grids.substr(start, end - start);
      start = end + 1;
      int n[3];
      char x1 = 0, x2 = 0, extra = 0;
      if (std::sscanf(spec.c_str(), "%d%c%d%c%d%c", &n[0], &x1, &n[1], &x2, &n[2], &extra) != 5 || x1 != 'x' ||
          x2 != 'x' || n[0] < 1 || n[1] < 1 || n[2] < 2)
        return usage("bad --grid entry '" + spec + "' (want NXxNYxNZ, e.g. 336x20x320)");
      GridCase gc;
      gc.cfg = base;
      GridConfig& g = gc.cfg.grid;
      // the config's spacing on the new grid
      g.Lx *= double(n[0]) / g.nx;
      g.Ly *= double(n[1]) / g.ny;
      g.Lz *= double(n[2]) / g.nz;
      g.nx = n[0];
      g.ny = n[1];
      g.nz = n[2];
      gc.name = spec;
      gc.warmup = warmup;
      cases.push_back(std::move(gc));
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  benchmark::RegisterBenchmark("BM_Triad/2^24", triad)->UseRealTime()->Unit(benchmark::kMicrosecond);
  for (GridCase& gc : cases) register_grid(&gc, steps, kernels);
  benchmark::AddCustomContext("granhydro_version", version_string());
  benchmark::AddCustomContext("granhydro_exec_space", ExecSpace::name());
  benchmark::AddCustomContext("granhydro_config", config);
  benchmark::AddCustomContext("granhydro_steps", std::to_string(steps));
  benchmark::AddCustomContext("granhydro_warmup", std::to_string(warmup));
  ::benchmark::Initialize(&bargc, rest.data());
  if (::benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;
  ::benchmark::RunSpecifiedBenchmarks();
  ::benchmark::Shutdown();
  return 0;
}
