#include "granhydro/boundary/walls.hpp"

#include "granhydro/boundary/wall_mirror.hpp"

namespace granhydro {
namespace {

struct MirrorWalls {
  Array4 W;
  int nz, gz;
  int i0, j0, NY, NX;  // the columns: [i0, i0 + NX) x [j0, j0 + NY)
  WallMirror rule;
  PrimRange vars;

  // side 0: below the plate, 1: above the ceiling; (c, r): the column's place in the box
  KOKKOS_INLINE_FUNCTION void operator()(const int side, const int layer, const int r, const int c) const {
    const int i = i0 + c, j = j0 + r;
    const bool top = side > 0;
    // ghost index and its mirror image across the wall face
    const int kg = top ? gz + nz + layer : gz - 1 - layer;
    const int km = top ? gz + nz - 1 - layer : gz + layer;
    rule.fill(W, kg, j, i, km, j, i, layer, top, vars);
  }
};

}  // namespace

void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff) {
  fill_wall_ghosts(W, grid, walls, g_eff, Box{0, 0, 0, grid.NX(), grid.NY(), 1});
}

void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff, const Box& c,
                      PrimRange r) {
  if (grid.gz == 0 || c.ni == 0 || c.nj == 0) return;
  const MirrorWalls mirror{W, grid.nz, grid.gz, c.i0, c.j0, c.nj, c.ni, WallMirror::of(walls, grid, g_eff), r};
  // Not through mesh/loops.hpp: the indices run over the ghost layers below the plate and above
  // the ceiling, two boxes apart, each ghost with its layer and side (what the rule needs).
  Kokkos::parallel_for("wall_ghosts", IndexPolicy<4>({0, 0, 0, 0}, {2, grid.gz, c.nj, c.ni}), mirror);
}

}  // namespace granhydro
