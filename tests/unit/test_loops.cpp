// The loop launcher (mesh/loops.hpp): the pattern follows the execution space, every cell of a box
// is visited exactly once whichever pattern runs, and each reduction keeps its order of summation.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "granhydro/mesh/loops.hpp"

// A named namespace, not the anonymous one: a CUDA build never calls RowOrCell::row(), and nvcc
// warns about an unreferenced member of a class with internal linkage.
namespace loops_test_kernels {
// A kernel with a row of its own: on host backends row() takes the whole row (counted apart).
struct RowOrCell {
  KOKKOS_INLINE_FUNCTION void row(int, int, int i0, int i1, double& cells, double& rows) const {
    cells += i1 - i0;
    rows += 1;
  }
  KOKKOS_INLINE_FUNCTION void operator()(int, int, int, double& cells, double&) const { cells += 1; }
};

// A kernel walked in blocks of rows (Step::row_block): each cell it is handed counted in hits, and
// a block that is empty or larger than loops_detail::RowBlocks allows counted as oversized.
struct BlockVisits {
  Kokkos::View<int***, granhydro::ExecSpace::memory_space> hits;
  KOKKOS_INLINE_FUNCTION void rows(int k0, int k1, int j0, int j1, int i0, int i1, double& cells,
                                   double& oversized) const {
    using granhydro::loops_detail::kRowBlock;
    using granhydro::loops_detail::kRowBlockJ;
    if (k1 <= k0 || j1 <= j0 || k1 - k0 > kRowBlock || j1 - j0 > kRowBlockJ) oversized += 1;
    for (int k = k0; k < k1; ++k)
      for (int j = j0; j < j1; ++j)
        for (int i = i0; i < i1; ++i) (*this)(k, j, i, cells, oversized);
  }
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& cells, double&) const {
    Kokkos::atomic_add(&hits(k, j, i), 1);
    cells += 1;
  }
};
}  // namespace loops_test_kernels

namespace {
using namespace granhydro;

TEST(Loops, PatternFollowsTheExecutionSpace) {
#if defined(KOKKOS_ENABLE_SERIAL)
  EXPECT_TRUE(is_host_execution_space<Kokkos::Serial>());
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
  EXPECT_TRUE(is_host_execution_space<Kokkos::OpenMP>());
#endif
#if defined(KOKKOS_ENABLE_CUDA)
  EXPECT_FALSE(is_host_execution_space<Kokkos::Cuda>());  // also with unified memory
#endif
  EXPECT_EQ(kHostLoops, is_host_execution_space<ExecSpace>());
  EXPECT_FALSE(is_host_execution_space<int>());
}

struct CountVisits {
  Kokkos::View<int***, ExecSpace::memory_space> hits;
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i) const { Kokkos::atomic_add(&hits(k, j, i), 1); }
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& sum) const { sum += 100 * k + 10 * j + i; }
};

TEST(Loops, EveryCellOfABoxOnce) {
  const Box b{1, 2, 3, 5, 4, 3};  // i0, j0, k0, ni, nj, nk
  CountVisits f{Kokkos::View<int***, ExecSpace::memory_space>("hits", 8, 8, 8)};
  for_each_cell("count_visits", b, f);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.hits);
  double expected = 0;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const bool inside = i >= 1 && i < 6 && j >= 2 && j < 6 && k >= 3 && k < 6;
        EXPECT_EQ(h(k, j, i), inside ? 1 : 0) << k << " " << j << " " << i;
        if (inside) expected += 100 * k + 10 * j + i;
      }
  EXPECT_EQ(sum_each_cell("sum_visits", b, f), expected);
}

// A value per cell whose sum depends on the order it is taken in: the 1s are lost against 1e16
// unless they meet each other first.
KOKKOS_INLINE_FUNCTION double ordered_value(int k, int j, int i) {
  const int c = (k * 7 + j) * 11 + i;
  return c % 5 == 0 ? 1e16 : (c % 5 == 2 ? -1e16 : 1.0 + 1e-3 * c);
}

struct OrderedSum {
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& sum) const { sum += ordered_value(k, j, i); }
};

// The cells as history.csv has always summed them: one flat index per cell on every backend.
struct FlatOrderedSum {
  Box b;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& sum) const {
    int k, j, i;
    b.index(id, k, j, i);
    sum += ordered_value(k, j, i);
  }
};

bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

#if defined(KOKKOS_ENABLE_SERIAL)
TEST(Loops, EachReductionKeepsItsOrderOfSummation) {
  const Box b{1, 2, 3, 9, 3, 4};
  double in_order = 0, by_rows = 0;
  for (int k = b.k0; k < b.k0 + b.nk; ++k)
    for (int j = b.j0; j < b.j0 + b.nj; ++j) {
      double row = 0;
      for (int i = b.i0; i < b.i0 + b.ni; ++i) {
        in_order += ordered_value(k, j, i);
        row += ordered_value(k, j, i);
      }
      by_rows += row;
    }
  ASSERT_FALSE(same_bytes(in_order, by_rows)) << "the values must tell the two orders apart";
  double cells = 0, flat = 0;
  reduce_each_cell<Kokkos::Serial>("ordered_cells", b, OrderedSum{}, cells);
  reduce_each_flat_cell<Kokkos::Serial>("ordered_flat", b, OrderedSum{}, flat);
  EXPECT_TRUE(same_bytes(cells, in_order)) << cells << " against " << in_order;
  EXPECT_TRUE(same_bytes(flat, in_order)) << flat << " against " << in_order;
  const double rows = sum_each_cell<Kokkos::Serial>("ordered_rows", b, OrderedSum{});
  EXPECT_TRUE(same_bytes(rows, by_rows)) << rows << " against " << by_rows;
}
#endif

TEST(Loops, TheFlatWalkSumsAsOneFlatIndexPerCell) {
  // 7 x 3 x 5 cells: on two threads the rows' halves and the cells' halves split elsewhere
  const Box b{0, 0, 0, 7, 3, 5};
  double flat = 0, reference = 0;
  reduce_each_flat_cell("ordered_flat", b, OrderedSum{}, flat);
  Kokkos::parallel_reduce("reference_flat", Kokkos::RangePolicy<ExecSpace>(0, b.size()), FlatOrderedSum{b}, reference);
  EXPECT_TRUE(same_bytes(flat, reference)) << flat << " against " << reference;
}

// Two order-sensitive sums (the second of the cells' squares over 1e16), as cells and, for the row
// walk, as a row summed in registers.
struct TwoOrderedSums {
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& a, double& b) const {
    const double v = ordered_value(k, j, i);
    a += v;
    b += v * v * 1e-16;
  }
};

// reduce_each_row_into and reduce_each_flat_cell_into: the sums left in device memory are the sums
// the same launch returns, bit for bit (driver/split_step.cpp reads them once a half step).
TEST(Loops, SumsLeftInDeviceMemoryAreTheReturnedSumsBitForBit) {
  const Box b{1, 0, 2, 13, 5, 7};
  Kokkos::View<double*, ExecSpace::memory_space> sums("sums", 5);
  const auto rows = row_sums<2>(TwoOrderedSums{});
  double a = 0, c = 0, fa = 0, fc = 0;
  reduce_each_row("returned_rows", b, rows, a, c);
  reduce_each_flat_cell("returned_flat", b, TwoOrderedSums{}, fa, fc);
  Kokkos::deep_copy(sums, -1.0);
  reduce_each_row_into<2>("left_rows", b, rows, DeviceSums<>(sums.data(), 2));
  reduce_each_flat_cell_into<2>("left_flat", b, TwoOrderedSums{}, DeviceSums<>(sums.data() + 2, 2));
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sums);
  EXPECT_TRUE(same_bytes(h(0), a)) << h(0) << " against " << a;
  EXPECT_TRUE(same_bytes(h(1), c)) << h(1) << " against " << c;
  EXPECT_TRUE(same_bytes(h(2), fa)) << h(2) << " against " << fa;
  EXPECT_TRUE(same_bytes(h(3), fc)) << h(3) << " against " << fc;
  EXPECT_EQ(h(4), -1.0) << "a launch wrote past its sums";
}

// Step::row_block (reduce_each_row_block_into: the fused RKL2 stage's host walk) visits every cell
// of a box once, in blocks of at most kRowBlock x kRowBlockJ rows; RowBlocks::of tiles any box's rows
// with no empty block and, for any thread count, with blocks enough for two or more a thread where
// the box has the rows.
TEST(Loops, RowBlocksCoverEveryRowOnceAndGiveEachThreadSeveral) {
  for (const Box b : {Box{1, 2, 3, 5, 70, 17}, Box{0, 0, 0, 3, 1, 9}, Box{2, 1, 0, 4, 33, 8}}) {
    const loops_test_kernels::BlockVisits f{
        Kokkos::View<int***, ExecSpace::memory_space>("hits", b.k0 + b.nk + 1, b.j0 + b.nj + 1, b.i0 + b.ni + 1)};
    Kokkos::View<double*, ExecSpace::memory_space> sums("sums", 2);
    reduce_each_row_block_into<2>("block_visits", b, f, DeviceSums<>(sums.data(), 2));
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.hits);
    const auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sums);
    int wrong = 0;
    for (int k = 0; k < int(h.extent(0)); ++k)
      for (int j = 0; j < int(h.extent(1)); ++j)
        for (int i = 0; i < int(h.extent(2)); ++i) {
          const bool inside =
              i >= b.i0 && i < b.i0 + b.ni && j >= b.j0 && j < b.j0 + b.nj && k >= b.k0 && k < b.k0 + b.nk;
          wrong += h(k, j, i) != (inside ? 1 : 0);
        }
    EXPECT_EQ(wrong, 0) << b.nj << " x " << b.nk << " rows";
    EXPECT_EQ(s(0), double(b.size()));
    EXPECT_EQ(s(1), 0.0) << "blocks empty or too large";
  }
  using loops_detail::kRowBlock;
  using loops_detail::kRowBlockJ;
  for (const int threads : {1, 2, 3, 8, 16, 64})
    for (int nk = 1; nk <= 40; ++nk)
      for (int nj = 1; nj <= 100; ++nj) {
        const loops_detail::RowBlocks r = loops_detail::RowBlocks::of(Box{0, 0, 0, 4, nj, nk}, threads);
        const std::string at =
            std::to_string(nj) + " x " + std::to_string(nk) + " rows, " + std::to_string(threads) + " threads";
        ASSERT_EQ(r.nk, (nk + kRowBlock - 1) / kRowBlock) << at;
        ASSERT_TRUE(r.rows_j >= 1 && r.rows_j <= kRowBlockJ) << at << ": " << r.rows_j;
        ASSERT_GE(r.nj * r.rows_j, nj) << at << ": a row left out";
        ASSERT_LT((r.nj - 1) * r.rows_j, nj) << at << ": an empty block";
        ASSERT_GE(long(r.nj) * r.nk, std::min(2L * threads, long(r.nk) * nj)) << at << ": too few blocks";
      }
}

// Several values at once: a count, a minimum and a maximum.
struct CountMinMax {
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& n, double& lo, double& hi) const {
    const double v = 100 * k + 10 * j + i;
    n += 1;
    lo = dmin(lo, v);
    hi = dmax(hi, v);
  }
};

// An array reduction: the cells counted by i mod 3.
struct CountByColumn {
  using value_type = double[];
  unsigned value_count = 3;
  KOKKOS_INLINE_FUNCTION void operator()(int, int, int i, double* v) const { v[i % 3] += 1; }
  KOKKOS_INLINE_FUNCTION void init(double* v) const { v[0] = v[1] = v[2] = 0; }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join(Dst dst, Src src) const {
    for (int c = 0; c < 3; ++c) dst[c] += src[c];
  }
};

TEST(Loops, ReductionsTakeSumsMinimaMaximaRowsAndArrays) {
  const Box b{1, 2, 3, 5, 4, 3};  // i from 1 to 5, j from 2 to 5, k from 3 to 5
  double n = 0, lo = 0, hi = 0;
  reduce_each_cell("count_min_max", b, CountMinMax{}, n, Kokkos::Min<double>(lo), Kokkos::Max<double>(hi));
  EXPECT_EQ(n, 60);
  EXPECT_EQ(lo, 321);
  EXPECT_EQ(hi, 555);

  double cells = 0, rows = 0;
  reduce_each_row("row_or_cell", b, loops_test_kernels::RowOrCell{}, cells, rows);
  EXPECT_EQ(cells, 60);
  EXPECT_EQ(rows, kHostLoops ? 12 : 0);

  std::vector<double> by_column(3);
  const Kokkos::View<double*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged> result(by_column.data(), 3);
  reduce_each_cell("count_by_column", b, CountByColumn{}, result);
  EXPECT_EQ(by_column, (std::vector<double>{12, 24, 24}));  // i = 3; 1, 4; 2, 5
}
}  // namespace
