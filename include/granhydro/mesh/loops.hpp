#pragma once
// The one place that decides how a kernel walks a box of cells or faces. Kernels are functors with
// operator()(k, j, i); this launcher maps them onto the backend:
//  - host backends (OpenMP, Serial): one iteration per (k, j) row with the i loop inside, so i
//    runs contiguously and vectorises, and no index is decoded per cell (a 64-bit division per
//    cell cost more than the viscous kernel itself);
//  - device backends (CUDA, HIP): one flat index per cell (AthenaK/Idefix style), decoded to
//    (k, j, i), which keeps neighbouring threads on neighbouring i (coalesced).
#include <type_traits>

#include "granhydro/compat.hpp"
#include "granhydro/mesh/grid.hpp"

namespace granhydro {

constexpr bool kHostLoops =
    Kokkos::SpaceAccessibility<Kokkos::HostSpace, ExecSpace::memory_space>::accessible;

template <class F>
struct RowLoop {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const int r) const {
    const int j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    for (int i = b.i0; i < b.i0 + b.ni; ++i) f(k, j, i);
  }
};

template <class F>
struct FlatLoop {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const long idx) const {
    int k, j, i;
    b.index(idx, k, j, i);
    f(k, j, i);
  }
};

template <class F>
struct RowLoopSum {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const int r, double& sum) const {
    const int j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    for (int i = b.i0; i < b.i0 + b.ni; ++i) f(k, j, i, sum);
  }
};

template <class F>
struct FlatLoopSum {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const long idx, double& sum) const {
    int k, j, i;
    b.index(idx, k, j, i);
    f(k, j, i, sum);
  }
};

template <class F>
void for_each_cell(const char* name, const Box& b, const F& f) {
  if constexpr (kHostLoops)
    Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, b.nj * b.nk), RowLoop<F>{f, b});
  else
    Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, b.size()), FlatLoop<F>{f, b});
}

// The same walk for kernels with operator()(k, j, i, double& sum) that also count or sum something.
template <class F>
double sum_each_cell(const char* name, const Box& b, const F& f) {
  double sum = 0;
  if constexpr (kHostLoops)
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace>(0, b.nj * b.nk), RowLoopSum<F>{f, b}, sum);
  else
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace>(0, b.size()), FlatLoopSum<F>{f, b}, sum);
  return sum;
}

}  // namespace granhydro
