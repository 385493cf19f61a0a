#include "granhydro/boundary/halo.hpp"

namespace granhydro {
namespace {

// Copy the periodic image into the ghost layers of direction dir, over the full extent of the
// other two directions (so corners are right once all directions are done in order x, y, z).
struct PeriodicWrap {
  Array4 a;
  int dir, n, gh;  // direction, interior cells along it, ghost width
  int b0, b1;      // first indices of the two other (array) directions, slowest first
  int e0, e1;      // and their extents

  // var x other0 x other1 x the 2 gh ghost positions along dir
  KOKKOS_INLINE_FUNCTION void operator()(const int v, const int p0, const int p1, const int gpos) const {
    const int o0 = b0 + p0, o1 = b1 + p1;
    const int c = gpos < gh ? gpos : n + gpos;  // ghost index along dir: [0, gh) or [n+gh, n+2gh)
    const int s = gpos < gh ? c + n : c - n;    // its periodic image in the interior
    if (dir == 0)
      a(v, o0, o1, c) = a(v, o0, o1, s);
    else if (dir == 1)
      a(v, o0, c, o1) = a(v, o0, s, o1);
    else
      a(v, c, o0, o1) = a(v, s, o0, o1);
  }
};

}  // namespace

void PeriodicHalo::exchange(const Array4& a) const { wrap_columns(a, Box{0, 0, 0, grid_.NX(), grid_.NY(), 1}); }

void PeriodicHalo::wrap_columns(const Array4& a, const Box& c) const {
  const int nvar = int(a.extent(0));
  const int dims[3] = {grid_.nx, grid_.ny, grid_.nz};
  const int ghosts[3] = {grid_.gx, grid_.gy, grid_.gz};
  for (int dir = 0; dir < 3; ++dir) {
    if (ghosts[dir] == 0 || !wrap_[dir]) continue;
    // The other two array directions, slowest first: z is whole, x and y those of the columns.
    int b0 = 0, b1, e0, e1;
    if (dir == 0) {
      e0 = grid_.NZ();
      b1 = c.j0;
      e1 = c.nj;
    } else if (dir == 1) {
      e0 = grid_.NZ();
      b1 = c.i0;
      e1 = c.ni;
    } else {
      b0 = c.j0;
      e0 = c.nj;
      b1 = c.i0;
      e1 = c.ni;
    }
    const PeriodicWrap wrap{a, dir, dims[dir], ghosts[dir], b0, b1, e0, e1};
    const char* names[3] = {"halo_x", "halo_y", "halo_z"};
    // Not through mesh/loops.hpp: the indices run over every variable and the ghost layers on both
    // sides of one direction (a box of cells only for a single variable and side).
    Kokkos::parallel_for(names[dir], IndexPolicy<4>({0, 0, 0, 0}, {nvar, e0, e1, 2 * ghosts[dir]}), wrap);
  }
}

}  // namespace granhydro
