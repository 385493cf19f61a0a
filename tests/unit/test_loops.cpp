// The loop launcher (mesh/loops.hpp): the pattern follows the execution space, and every cell of a
// box is visited exactly once whichever pattern runs.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include "granhydro/mesh/loops.hpp"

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
}  // namespace
