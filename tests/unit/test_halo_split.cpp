// The split of a box for overlapping a halo exchange (mesh/halo_split.hpp): the inner part and the
// rims cover the box exactly once, and no index of the inner part lies within the ghost width of a
// late direction's ghosts — so a stencil of that reach run over it reads interior cells only.
#include <gtest/gtest.h>

#include <vector>

#include "granhydro/mesh/halo_split.hpp"

namespace {
using namespace granhydro;

Grid block(int nx, int ny, int nz) { return Grid::make(nx, ny, nz, nx, ny, nz); }

// Visits of each index of the grid's array by the split's boxes (inner and rims).
std::vector<int> visits(const HaloSplit& s, const Grid& g) {
  std::vector<int> hits(size_t(g.NX()) * g.NY() * g.NZ(), 0);
  auto mark = [&](const Box& b) {
    for (long q = 0; q < b.size(); ++q) {
      int k, j, i;
      b.index(q, k, j, i);
      ++hits[(size_t(k) * g.NY() + j) * g.NX() + i];
    }
  };
  mark(s.inner);
  for (int r = 0; r < s.rims; ++r) mark(s.rim[r]);
  return hits;
}

bool inside(const Box& b, int k, int j, int i) {
  return i >= b.i0 && i < b.i0 + b.ni && j >= b.j0 && j < b.j0 + b.nj && k >= b.k0 && k < b.k0 + b.nk;
}

void expect_exact_cover(const Box& b, const Grid& g, bool late_x, bool late_y) {
  const HaloSplit s = split_by_halo(b, g, late_x, late_y);
  ASSERT_LE(s.rims, 4);
  const std::vector<int> hits = visits(s, g);
  for (int k = 0; k < g.NZ(); ++k)
    for (int j = 0; j < g.NY(); ++j)
      for (int i = 0; i < g.NX(); ++i)
        ASSERT_EQ(hits[(size_t(k) * g.NY() + j) * g.NX() + i], inside(b, k, j, i) ? 1 : 0)
            << "index (" << k << ", " << j << ", " << i << ") of a " << g.nx << " x " << g.ny << " block";
  for (int r = 0; r < s.rims; ++r) EXPECT_GT(s.rim[r].size(), 0) << "an empty rim";
  // The inner part reads nothing within the ghost width of a late direction's ghosts: a face at c
  // reads cells c - g .. c + g - 1, a cell c - g .. c + g; both stay inside [g, n + g).
  const Box& in = s.inner;
  if (in.size() == 0) return;
  if (late_x && g.gx > 0) {
    EXPECT_GE(in.i0 - g.gx, g.gx);
    EXPECT_LE(in.i0 + in.ni - 1 + g.gx, g.gx + g.nx - 1);
  }
  if (late_y && g.gy > 0) {
    EXPECT_GE(in.j0 - g.gy, g.gy);
    EXPECT_LE(in.j0 + in.nj - 1 + g.gy, g.gy + g.ny - 1);
  }
}

TEST(HaloSplit, InnerAndRimsCoverEveryFaceAndCellOnceWhateverIsLate) {
  for (const Grid& g : {block(12, 8, 6), block(24, 1, 5), block(5, 7, 3), block(2, 2, 2), block(3, 9, 1)})
    for (bool lx : {false, true})
      for (bool ly : {false, true}) {
        expect_exact_cover(g.interior(), g, lx, ly);
        for (int d = 0; d < 3; ++d)
          if (g.active(d)) expect_exact_cover(g.faces(d), g, lx, ly);  // the faces the solver uses
      }
}

TEST(HaloSplit, NothingLateLeavesTheBoxWholeAndASmallBlockAllRim) {
  const Grid g = block(12, 8, 6);
  const HaloSplit whole = split_by_halo(g.faces(0), g, false, false);
  EXPECT_EQ(whole.rims, 0);
  EXPECT_EQ(whole.inner.size(), g.faces(0).size());
  // x late: two rims of the ghost width each (faces [2, 4) and [12, 15)), the inner faces [4, 12).
  const HaloSplit x = split_by_halo(g.faces(0), g, true, false);
  ASSERT_EQ(x.rims, 2);
  EXPECT_EQ(x.inner.i0, 2 * kGhost);
  EXPECT_EQ(x.inner.ni, g.nx - 2 * kGhost);
  EXPECT_EQ(x.rim[0].ni + x.rim[1].ni, g.nx + 1 - x.inner.ni);
  // Both late: the y rims span the inner x range only (the corners belong to the x rims).
  const HaloSplit xy = split_by_halo(g.interior(), g, true, true);
  ASSERT_EQ(xy.rims, 4);
  EXPECT_EQ(xy.rim[2].ni, xy.inner.ni);
  // A block no wider than twice the ghost width has no inner part: everything waits.
  const Grid narrow = block(4, 8, 6);
  const HaloSplit n = split_by_halo(narrow.faces(0), narrow, true, false);
  EXPECT_EQ(n.inner.size(), 0);
  EXPECT_EQ(n.rims, 1);
}

// The columns whose ghosts begin() fills and those finish() fills: every column once, the late
// directions' ghost columns (and only they) left for finish().
TEST(HaloSplit, ColumnsOnTimeAndLateTogetherAreEveryColumnOnce) {
  for (const Grid& g : {block(12, 8, 6), block(24, 1, 5), block(3, 9, 1)})
    for (bool lx : {false, true})
      for (bool ly : {false, true}) {
        std::vector<int> hits(size_t(g.NX()) * g.NY(), 0);
        auto mark = [&](const Box& c, int w) {
          for (int j = c.j0; j < c.j0 + c.nj; ++j)
            for (int i = c.i0; i < c.i0 + c.ni; ++i) hits[size_t(j) * g.NX() + i] += w;
        };
        mark(columns_on_time(g, lx, ly), 1);
        Box late[4];
        const int n = columns_late(g, lx, ly, late);
        ASSERT_LE(n, 4);
        for (int q = 0; q < n; ++q) mark(late[q], 10);
        for (int j = 0; j < g.NY(); ++j)
          for (int i = 0; i < g.NX(); ++i) {
            const bool ghost = (lx && g.gx > 0 && (i < g.gx || i >= g.gx + g.nx)) ||
                               (ly && g.gy > 0 && (j < g.gy || j >= g.gy + g.ny));
            EXPECT_EQ(hits[size_t(j) * g.NX() + i], ghost ? 10 : 1) << "column (" << i << ", " << j << ")";
          }
      }
}

}  // namespace
