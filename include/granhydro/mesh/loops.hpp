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

// Whether an execution space runs on the host's cores. Decided by the execution space, not by where
// its memory lives: a CUDA build with unified memory can read its fields from the host, but its
// kernels still run as GPU threads and want the flat, coalesced pattern.
template <class E>
constexpr bool is_host_execution_space() {
  bool host = false;
#if defined(KOKKOS_ENABLE_SERIAL)
  host = host || std::is_same<E, Kokkos::Serial>::value;
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
  host = host || std::is_same<E, Kokkos::OpenMP>::value;
#endif
#if defined(KOKKOS_ENABLE_THREADS)
  host = host || std::is_same<E, Kokkos::Threads>::value;
#endif
#if defined(KOKKOS_ENABLE_HPX)
  host = host || std::is_same<E, Kokkos::Experimental::HPX>::value;
#endif
  return host;
}

// The loop pattern of every kernel (below).
constexpr bool kHostLoops = is_host_execution_space<ExecSpace>();
// Whether the fields' memory is readable from the host (no mirror copy needed for output); with
// unified memory this is true while kHostLoops is false.
constexpr bool kHostMemory = Kokkos::SpaceAccessibility<Kokkos::HostSpace, ExecSpace::memory_space>::accessible;

template <class F>
struct RowLoop {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const int r) const {
    const int j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    // Bounds in locals: the compiler cannot prove the kernel's stores leave b alone, and a bound
    // it must reload keeps it from counting (and vectorising) the loop.
    const int i0 = b.i0, i1 = b.i0 + b.ni;
    for (int i = i0; i < i1; ++i) f(k, j, i);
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
    // A local accumulator: the reference could alias the kernel's stores, which keeps the compiler
    // from holding the sum in a register (or vectorising the row).
    double s = 0;
    const int i0 = b.i0, i1 = b.i0 + b.ni;
    for (int i = i0; i < i1; ++i) f(k, j, i, s);
    sum += s;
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

// Kernels that also provide row(k, j, i0, i1) (a whole row of i on host backends, to set up row
// pointers once and let the compiler vectorise the i loop); device backends call operator()(k, j, i).
template <class F>
struct RowsLoop {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const int r) const {
    const int j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    f.row(k, j, b.i0, b.i0 + b.ni);
  }
};

template <class F>
void for_each_row(const char* name, const Box& b, const F& f) {
  if constexpr (kHostLoops)
    Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, b.nj * b.nk), RowsLoop<F>{f, b});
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

// The same for a kernel with operator()(k, j, i, double& sum) that also provides
// row(k, j, i0, i1, double& sum) on host backends (a whole row from row pointers, vectorised).
template <class F>
struct RowsLoopSum {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const int r, double& sum) const {
    const int j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    f.row(k, j, b.i0, b.i0 + b.ni, sum);
  }
};

template <class F>
double sum_each_row(const char* name, const Box& b, const F& f) {
  double sum = 0;
  if constexpr (kHostLoops)
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace>(0, b.nj * b.nk), RowsLoopSum<F>{f, b}, sum);
  else
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace>(0, b.size()), FlatLoopSum<F>{f, b}, sum);
  return sum;
}

// The same walk for a kernel with cell(k, j, i, a, b, c) that sums three things (the RKL2 stage:
// cells left unwritten, floor hits, floor energy).
template <class Kernel>
struct Sum3Walk {
  Kernel kernel;
  Box box;
  KOKKOS_INLINE_FUNCTION void operator()(const int r, double& a, double& b, double& c) const {
    const int j = box.j0 + r % box.nj, k = box.k0 + r / box.nj;
    double sa = 0, sb = 0, sc = 0;
    for (int i = box.i0; i < box.i0 + box.ni; ++i) kernel.cell(k, j, i, sa, sb, sc);
    a += sa;
    b += sb;
    c += sc;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& a, double& b, double& c) const {
    int k, j, i;
    box.index(id, k, j, i);
    kernel.cell(k, j, i, a, b, c);
  }
};

template <class Kernel>
void sum3_each_cell(const char* name, const Box& box, const Kernel& kernel, double& a, double& b, double& c) {
  const Sum3Walk<Kernel> walk{kernel, box};
  if constexpr (kHostLoops)
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace, int>(0, box.nj * box.nk), walk, a, b, c);
  else
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace, long>(0, box.size()), walk, a, b, c);
}

// The same for a kernel that also provides row(k, j, i0, i1, a, b, c) on host backends (a whole
// row from row pointers, vectorised); device backends call cell(k, j, i, a, b, c).
template <class Kernel>
struct Sum3Rows {
  Kernel kernel;
  Box box;
  KOKKOS_INLINE_FUNCTION void operator()(const int r, double& a, double& b, double& c) const {
    const int j = box.j0 + r % box.nj, k = box.k0 + r / box.nj;
    kernel.row(k, j, box.i0, box.i0 + box.ni, a, b, c);
  }
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& a, double& b, double& c) const {
    int k, j, i;
    box.index(id, k, j, i);
    kernel.cell(k, j, i, a, b, c);
  }
};

template <class Kernel>
void sum3_each_row(const char* name, const Box& box, const Kernel& kernel, double& a, double& b, double& c) {
  const Sum3Rows<Kernel> walk{kernel, box};
  if constexpr (kHostLoops)
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace, int>(0, box.nj * box.nk), walk, a, b, c);
  else
    Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace, long>(0, box.size()), walk, a, b, c);
}

}  // namespace granhydro
