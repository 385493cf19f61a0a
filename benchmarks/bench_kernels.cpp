// Kernel microbenchmarks. A plain copy kernel over the same bytes gives the achievable bandwidth,
// so each kernel's GB/s can be read as a fraction of it.
#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include "granhydro/physics/granular.hpp"

namespace {

using View1 = Kokkos::View<double*>;

void report(benchmark::State& state, long cells, long bytes_per_cell) {
  state.counters["cells/s"] = benchmark::Counter(double(cells), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["B/s"] = benchmark::Counter(double(cells * bytes_per_cell),
                                             benchmark::Counter::kIsIterationInvariantRate,
                                             benchmark::Counter::kIs1024);
}

void BM_Copy(benchmark::State& state) {
  const long n = state.range(0);
  View1 a("a", n), b("b", n);
  Kokkos::deep_copy(a, 1.0);
  for (auto _ : state) {
    Kokkos::parallel_for("copy", n, KOKKOS_LAMBDA(const long i) { b(i) = a(i); });
    Kokkos::fence();
  }
  report(state, n, 16);
}
BENCHMARK(BM_Copy)->Arg(1 << 22)->UseRealTime();

// Pointwise constitutive model (p, c, mu, lambda, kappa, gamma) per cell: the compute-bound part.
void BM_ConstitutiveModel(benchmark::State& state) {
  const long n = state.range(0);
  View1 nv("n", n), T("T", n), out("out", n);
  Kokkos::parallel_for("init", n, KOKKOS_LAMBDA(const long i) {
    nv(i) = 1.2 * (i % 1000) / 1000.0 + 1e-4;
    T(i) = 0.5;
  });
  const granhydro::Granular g;
  for (auto _ : state) {
    Kokkos::parallel_for("constitutive", n, KOKKOS_LAMBDA(const long i) {
      const auto t = g.transport(nv(i), T(i));
      out(i) = g.pressure(nv(i), T(i)) + g.sound_speed(nv(i), T(i)) + t.mu + t.lambda + t.kappa +
               g.collisional_loss(nv(i), T(i));
    });
    Kokkos::fence();
  }
  report(state, n, 24);
}
BENCHMARK(BM_ConstitutiveModel)->Arg(1 << 20)->UseRealTime();

}  // namespace
