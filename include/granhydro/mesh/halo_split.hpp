#pragma once
// A box of faces or cells split for overlapping a halo exchange with the work that does not wait
// for it (boundary/block_halo.hpp): `inner` reads no ghost of a late direction, `rim` is the rest.
//
// No stencil reaches further than the ghost width g (MUSCL: two cells either side of a face; the
// viscous one: one), so an index at least g inside a late direction's interior, array index in
// [2g, n) for interior cells at [g, n + g), reads interior cells only. That bound serves faces and
// cells alike: the face at array index c is the lower face of cell c and reads cells c - g to
// c + g - 1. The rims are at most four slabs: the low and high x ends over the whole box, then the
// low and high y ends over the inner x range. Together with `inner` they cover the box exactly
// once, so a kernel run over all of them computes every face once, as over the box itself.
#include <utility>

#include "granhydro/mesh/grid.hpp"

namespace granhydro {

struct HaloSplit {
  Box inner;
  Box rim[4];
  int rims = 0;
};

inline HaloSplit split_by_halo(const Box& b, const Grid& g, bool late_x, bool late_y) {
  HaloSplit s;
  auto interval = [](int lo, int n, bool late, int ghost, int interior) {
    // The part of [lo, lo + n) at least `ghost` inside the interior [ghost, ghost + interior).
    if (!late) return std::pair<int, int>(lo, lo + n);
    const int a = lo > 2 * ghost ? lo : 2 * ghost, e = lo + n < interior ? lo + n : interior;
    return e > a ? std::pair<int, int>(a, e) : std::pair<int, int>(lo, lo);  // empty: all rim
  };
  const std::pair<int, int> x = interval(b.i0, b.ni, late_x && g.gx > 0, g.gx, g.nx);
  const std::pair<int, int> y = interval(b.j0, b.nj, late_y && g.gy > 0, g.gy, g.ny);
  auto add = [&s](int i0, int i1, int j0, int j1, const Box& k) {
    if (i1 > i0 && j1 > j0) s.rim[s.rims++] = Box{i0, j0, k.k0, i1 - i0, j1 - j0, k.nk};
  };
  const int i_end = b.i0 + b.ni, j_end = b.j0 + b.nj;
  const bool x_empty = x.second == x.first, y_empty = y.second == y.first;
  if (x_empty || y_empty) {  // nothing reads interior cells only: the whole box waits
    add(b.i0, i_end, b.j0, j_end, b);
    s.inner = Box{b.i0, b.j0, b.k0, 0, 0, 0};
    return s;
  }
  add(b.i0, x.first, b.j0, j_end, b);
  add(x.second, i_end, b.j0, j_end, b);
  add(x.first, x.second, b.j0, y.first, b);
  add(x.first, x.second, y.second, j_end, b);
  s.inner = Box{x.first, y.first, b.k0, x.second - x.first, y.second - y.first, b.nk};
  return s;
}

// The columns (i, j, every k; k0 and nk unused) whose ghosts begin() can fill at once: all but
// the ghost columns of the late directions. Their walls and local wraps are done then; those of
// the late columns (columns_late: the rest, at most four boxes) once the messages have landed,
// so each ghost is still written once a fill.
inline Box columns_on_time(const Grid& g, bool late_x, bool late_y) {
  const bool x = late_x && g.gx > 0, y = late_y && g.gy > 0;
  return Box{x ? g.gx : 0, y ? g.gy : 0, 0, x ? g.nx : g.NX(), y ? g.ny : g.NY(), 1};
}

inline int columns_late(const Grid& g, bool late_x, bool late_y, Box out[4]) {
  const Box c = columns_on_time(g, late_x, late_y);
  int n = 0;
  auto add = [&](int i0, int i1, int j0, int j1) {
    if (i1 > i0 && j1 > j0) out[n++] = Box{i0, j0, 0, i1 - i0, j1 - j0, 1};
  };
  add(0, c.i0, 0, g.NY());
  add(c.i0 + c.ni, g.NX(), 0, g.NY());
  add(c.i0, c.i0 + c.ni, 0, c.j0);
  add(c.i0, c.i0 + c.ni, c.j0 + c.nj, g.NY());
  return n;
}

}  // namespace granhydro
