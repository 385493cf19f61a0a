#pragma once
// The one place that decides how a kernel walks a box of cells or faces, for loops and reductions
// alike. Kernels are functors with operator()(k, j, i) (a loop) or operator()(k, j, i, v...) (a
// reduction: the cell adds to, or folds into, each value v); these launchers map them onto the
// backend:
//  - host backends (OpenMP, Serial): one iteration per (k, j) row with the i loop inside, so i
//    runs contiguously and vectorises, and no index is decoded per cell (a 64-bit division per
//    cell cost more than the viscous kernel itself);
//  - device backends (CUDA, HIP): one flat index per cell (AthenaK/Idefix style), decoded to
//    (k, j, i), which keeps neighbouring threads on neighbouring i (coalesced).
// The launches that walk ghost layers or message buffers rather than a box (the wall and periodic
// ghosts, the halo's packs) index themselves; each says why where it is launched.
//
// Launchers (Space: the execution space, the solver's unless a test runs another):
//   for_each_cell(name, box, f)                 f(k, j, i) per cell
//   for_each_row(name, box, f)                  f.row(k, j, i0, i1) per row on host backends
//   reduce_each_cell(name, box, f, values...)   f(k, j, i, v...) per cell, into the values directly
//   reduce_each_row(name, box, f, values...)    f.row(k, j, i0, i1, v...) per row on host backends
//   reduce_each_flat_cell(name, box, f, ...)    one flat index per cell on every backend
//   sum_each_cell(name, box, f), sum_each_row   one sum, returned
//   reduce_each_row_into<N>(name, box, f, sums)  N sums left in a View (DeviceSums): no wait
//   reduce_each_row_block_into<N>(...)           the same, f.rows(k0, k1, j0, j1, i0, i1, v...) a block of rows
//   reduce_each_flat_cell_into<N>(...)           the same, one flat index per cell
// values: doubles (summed), Kokkos reducers (Kokkos::Min<double>(x), ...), or, for a kernel that
// declares an array value_type (value_count, init, join, as Kokkos's array reductions), one View.
//
// The order of a reduction is part of its result (a sum's last bits, a NaN's fate in a minimum),
// and the bitwise tests pin it: reduce_each_cell folds each cell into the thread's values in cell
// order; reduce_each_row hands the kernel its row (which may sum it in registers first, as
// row_sums() does: sum_each_cell); reduce_each_flat_cell splits the threads' shares by cells, not
// by rows, which is the order history.csv's global sums have always had.
#include <type_traits>
#include <utility>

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

namespace loops_detail {

// What one index of a launch stands for: a (k, j) row whose cells the launcher walks, a row handed
// whole to the kernel's row(), a block of rows handed whole to its rows(), or one cell.
enum class Step { cells_of_row, row, row_block, cell };

// The rows a host iteration of Step::row_block hands over: up to kRowBlock along k by up to
// kRowBlockJ along j, through which a kernel carries what a row shares with the next (the fused
// parabolic stage's z and y faces). A box's j rows are split into equal blocks (no sliver) of at
// most kRowBlockJ, and into more where the blocks would be too few to share among the threads:
// about kBlocksPerThread each (at least half that, by the rounding) where the box has the rows
// (BD11's 3D box, 20 j rows by 16 blocks along k: one j block on 2 threads, four of 5 rows on 16).
constexpr int kRowBlock = 8, kRowBlockJ = 32, kBlocksPerThread = 4;

struct RowBlocks {
  int nk = 0, nj = 0, rows_j = 0;  // blocks along k and j; rows a j block holds (the last: fewer)
  static RowBlocks of(const Box& b, int threads) {
    if (b.nj <= 0 || b.nk <= 0) return {};
    const int nk = (b.nk + kRowBlock - 1) / kRowBlock;
    const int want = (kBlocksPerThread * threads + nk - 1) / nk;  // j blocks for enough of them
    int nj = (b.nj + kRowBlockJ - 1) / kRowBlockJ;
    nj = want > nj ? (want < b.nj ? want : b.nj) : nj;
    const int rows = (b.nj + nj - 1) / nj;
    return {nk, (b.nj + rows - 1) / rows, rows};
  }
};

template <Step S>
constexpr Step on(bool host) {
  return host ? S : Step::cell;
}

template <Step S>
long extent(const Box& b, const RowBlocks& blocks = {}) {
  if constexpr (S == Step::row_block) return long(blocks.nj) * blocks.nk;
  return S == Step::cell ? b.size() : long(b.nj) * b.nk;
}

// blocks: Step::row_block's (RowBlocks::of), unused by the other steps.
template <Step S, class F, class... V>
KOKKOS_FORCEINLINE_FUNCTION void visit(const F& f, const Box& b, const RowBlocks& blocks, const long idx, V&&... v) {
  if constexpr (S == Step::cell) {
    int k, j, i;
    b.index(idx, k, j, i);
    f(k, j, i, v...);
  } else if constexpr (S == Step::row_block) {
    const int r = int(idx), j0 = b.j0 + (r % blocks.nj) * blocks.rows_j, k0 = b.k0 + (r / blocks.nj) * kRowBlock;
    const int k1 = k0 + kRowBlock < b.k0 + b.nk ? k0 + kRowBlock : b.k0 + b.nk;
    const int j1 = j0 + blocks.rows_j < b.j0 + b.nj ? j0 + blocks.rows_j : b.j0 + b.nj;
    f.rows(k0, k1, j0, j1, b.i0, b.i0 + b.ni, v...);
  } else {
    const int r = int(idx), j = b.j0 + r % b.nj, k = b.k0 + r / b.nj;
    // Bounds in locals: the compiler cannot prove the kernel's stores leave b alone, and a bound
    // it must reload keeps it from counting (and vectorising) the loop.
    const int i0 = b.i0, i1 = b.i0 + b.ni;
    if constexpr (S == Step::row)
      f.row(k, j, i0, i1, v...);
    else
      for (int i = i0; i < i1; ++i) f(k, j, i, v...);
  }
}

template <Step S, class F>
struct Loop {
  F f;
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const long idx) const { visit<S>(f, b, RowBlocks{}, idx); }
};

// V...: the type of each reduced value (one operator(), so that Kokkos can read them off it).
template <Step S, class F, class... V>
struct Reduce {
  F f;
  Box b;
  RowBlocks blocks;
  KOKKOS_INLINE_FUNCTION void operator()(const long idx, V&... v) const { visit<S>(f, b, blocks, idx, v...); }
};

// A kernel that reduces into an array of value_count doubles, with its own init and join.
template <Step S, class F>
struct ReduceArray {
  using value_type = typename F::value_type;
  using size_type = unsigned;
  size_type value_count;
  F f;
  Box b;
  RowBlocks blocks;
  KOKKOS_INLINE_FUNCTION void operator()(const long idx, value_type v) const { visit<S>(f, b, blocks, idx, v); }
  KOKKOS_INLINE_FUNCTION void init(value_type v) const { f.init(v); }
  // Kokkos 3 joins volatile arrays, 4 and later plain ones
#if KOKKOS_VERSION < 40000
  using join_dst = volatile double*;
  using join_src = const volatile double*;
#else
  using join_dst = double*;
  using join_src = const double*;
#endif
  KOKKOS_INLINE_FUNCTION void join(join_dst dst, join_src src) const { f.join(dst, src); }
};

template <class F, class = void>
struct reduces_array : std::false_type {};
template <class F>
struct reduces_array<F, std::void_t<typename F::value_type>> : std::true_type {};

// The value a reducer argument reduces: a double, or a Kokkos reducer's value_type (a reducer
// names itself as `reducer`, in every Kokkos version).
template <class R, class = void>
struct reduced {
  using type = R;
};
template <class R>
struct reduced<R, std::void_t<typename R::reducer>> {
  using type = typename R::value_type;
};
template <class R>
using reduced_t = typename reduced<std::remove_cv_t<std::remove_reference_t<R>>>::type;

template <class Space, Step S, class F, class... R>
void reduce(const char* name, const Box& b, const F& f, R&&... values) {
  RowBlocks blocks;
  if constexpr (S == Step::row_block) blocks = RowBlocks::of(b, Space().concurrency());
  const Kokkos::RangePolicy<Space> policy(0, extent<S>(b, blocks));
  if constexpr (reduces_array<F>::value) {
    static_assert(sizeof...(R) == 1, "an array reduction has one result, a View");
    Kokkos::parallel_reduce(name, policy, ReduceArray<S, F>{unsigned(f.value_count), f, b, blocks},
                            std::forward<R>(values)...);
  } else {
    Kokkos::parallel_reduce(name, policy, Reduce<S, F, reduced_t<R>...>{f, b, blocks}, std::forward<R>(values)...);
  }
}

// A cell kernel's row summed in registers, then added to the values (a local accumulator: a
// reference could alias the kernel's stores, which keeps the compiler from holding the sums in
// registers or vectorising the row). Device backends call the cell kernel directly.
template <class F, std::size_t... n>
struct RowSums {
  F f;
  template <class... V>
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1, V&... v) const {
    double s[sizeof...(n)] = {};
    for (int i = i0; i < i1; ++i) f(k, j, i, s[n]...);
    ((v += s[n]), ...);
  }
  template <class... V>
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, V&... v) const {
    f(k, j, i, v...);
  }
};

template <class F, std::size_t... n>
RowSums<F, n...> row_sums(const F& f, std::index_sequence<n...>) {
  return {f};
}

// A kernel of N summed doubles (f(k, j, i, v...) and, on host backends, f.row(..., v...)) as an
// array reduction into N doubles, so that its result can be a View in the kernel's own memory.
template <class F, std::size_t... n>
struct SumsIntoArray {
  using value_type = double[];
  static constexpr unsigned value_count = sizeof...(n);
  F f;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double* v) const {
    f(k, j, i, v[n]...);
  }
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1, double* v) const {
    f.row(k, j, i0, i1, v[n]...);
  }
  KOKKOS_INLINE_FUNCTION void rows(const int k0, const int k1, const int j0, const int j1, const int i0, const int i1,
                                   double* v) const {
    f.rows(k0, k1, j0, j1, i0, i1, v[n]...);
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const { ((v[n] = 0.0), ...); }
  template <class D, class S>
  KOKKOS_INLINE_FUNCTION void join(D dst, S src) const {
    ((dst[n] += src[n]), ...);
  }
};

template <class F, std::size_t... n>
SumsIntoArray<F, n...> sums_into_array(const F& f, std::index_sequence<n...>) {
  return {f};
}

}  // namespace loops_detail

// N doubles in the memory of Space's kernels: where a reduction can leave its sums without the host
// waiting for them (reduce_each_row_into).
template <class Space = ExecSpace>
using DeviceSums = Kokkos::View<double*, typename Space::memory_space, Kokkos::MemoryUnmanaged>;

template <class Space = ExecSpace, class F>
void for_each_cell(const char* name, const Box& b, const F& f) {
  using namespace loops_detail;
  constexpr Step S = on<Step::cells_of_row>(is_host_execution_space<Space>());
  Kokkos::parallel_for(name, Kokkos::RangePolicy<Space>(0, extent<S>(b)), Loop<S, F>{f, b});
}

// Kernels that also provide row(k, j, i0, i1) (a whole row of i on host backends, to set up row
// pointers once and let the compiler vectorise the i loop); device backends call operator()(k, j, i).
template <class Space = ExecSpace, class F>
void for_each_row(const char* name, const Box& b, const F& f) {
  using namespace loops_detail;
  constexpr Step S = on<Step::row>(is_host_execution_space<Space>());
  Kokkos::parallel_for(name, Kokkos::RangePolicy<Space>(0, extent<S>(b)), Loop<S, F>{f, b});
}

template <class Space = ExecSpace, class F, class... R>
void reduce_each_cell(const char* name, const Box& b, const F& f, R&&... values) {
  using namespace loops_detail;
  reduce<Space, on<Step::cells_of_row>(is_host_execution_space<Space>())>(name, b, f, std::forward<R>(values)...);
}

// For a kernel that also provides row(k, j, i0, i1, v...) on host backends (a whole row from row
// pointers, vectorised); device backends call operator()(k, j, i, v...).
template <class Space = ExecSpace, class F, class... R>
void reduce_each_row(const char* name, const Box& b, const F& f, R&&... values) {
  using namespace loops_detail;
  reduce<Space, on<Step::row>(is_host_execution_space<Space>())>(name, b, f, std::forward<R>(values)...);
}

// reduce_each_row (each_flat_cell) with its N sums written to `sums` (N doubles of Space's memory)
// instead of returned: on a GPU the launch does not wait, and the host reads the sums of many
// launches at once (driver/split_step.cpp: one wait a half step). The same sums, in the same order,
// bit for bit: a thread's share of N scalar sums and of an N-array are folded alike.
template <std::size_t N, class Space = ExecSpace, class F>
void reduce_each_row_into(const char* name, const Box& b, const F& f, const DeviceSums<Space>& sums) {
  using namespace loops_detail;
  reduce<Space, on<Step::row>(is_host_execution_space<Space>())>(
      name, b, sums_into_array(f, std::make_index_sequence<N>()), sums);
}

// The same for a kernel that also provides rows(k0, k1, j0, j1, i0, i1, v...) on host backends: a
// block of rows (loops_detail::RowBlocks: up to kRowBlock along k by kRowBlockJ along j, fewer
// along j where the threads need more blocks) at once, which the kernel walks, adding its rows to
// the sums in its own order. A thread's rows come in another order than reduce_each_row's where
// the box has several j (and the blocks depend on the thread count), so sums may differ from its
// in the last bits there (one j: the same bits).
template <std::size_t N, class Space = ExecSpace, class F>
void reduce_each_row_block_into(const char* name, const Box& b, const F& f, const DeviceSums<Space>& sums) {
  using namespace loops_detail;
  reduce<Space, on<Step::row_block>(is_host_execution_space<Space>())>(
      name, b, sums_into_array(f, std::make_index_sequence<N>()), sums);
}

template <std::size_t N, class Space = ExecSpace, class F>
void reduce_each_flat_cell_into(const char* name, const Box& b, const F& f, const DeviceSums<Space>& sums) {
  using namespace loops_detail;
  reduce<Space, Step::cell>(name, b, sums_into_array(f, std::make_index_sequence<N>()), sums);
}

// One flat index per cell on every backend, host ones included (a division per cell: for the
// reductions that run once per history row, whose order of summation the history keeps).
template <class Space = ExecSpace, class F, class... R>
void reduce_each_flat_cell(const char* name, const Box& b, const F& f, R&&... values) {
  loops_detail::reduce<Space, loops_detail::Step::cell>(name, b, f, std::forward<R>(values)...);
}

// A cell kernel f(k, j, i, v...) summed per row in registers on host backends, then over the rows;
// the sums of sum_each_cell and of any kernel that wants its row sums kept apart from its stores.
template <std::size_t N, class F>
auto row_sums(const F& f) {
  return loops_detail::row_sums(f, std::make_index_sequence<N>());
}

template <class Space = ExecSpace, class F>
double sum_each_cell(const char* name, const Box& b, const F& f) {
  double sum = 0;
  reduce_each_row<Space>(name, b, row_sums<1>(f), sum);
  return sum;
}

template <class Space = ExecSpace, class F>
double sum_each_row(const char* name, const Box& b, const F& f) {
  double sum = 0;
  reduce_each_row<Space>(name, b, f, sum);
  return sum;
}

}  // namespace granhydro
