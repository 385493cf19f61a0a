#pragma once
// STREAM's triad a = b + s c on n doubles (3 arrays; 2^24 gives 128 MiB each, beyond any cache),
// counted as STREAM counts it (24 bytes an element, no write-allocate): the bandwidth each
// kernel's bytes/s is read against, measured in the same run by both benchmark programs. (A named
// function: nvcc takes no device lambda inside another lambda.)
#include <benchmark/benchmark.h>
#include <Kokkos_Core.hpp>

#include "granhydro/compat.hpp"

namespace granhydro {

inline void stream_triad(benchmark::State& st, long n) {
  Kokkos::View<double*, ExecSpace::memory_space> a("a", n), b("b", n), c("c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const double s = 3.0;
  for (auto _ : st) {
    Kokkos::parallel_for(
        "triad", Policy(0, n), KOKKOS_LAMBDA(const long i) { a(i) = b(i) + s * c(i); });
    Kokkos::fence();
  }
  st.counters["cells"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
  st.counters["bytes"] = benchmark::Counter(24.0 * double(n), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace granhydro
