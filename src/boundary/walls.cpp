#include "granhydro/boundary/walls.hpp"

namespace granhydro {
namespace {

struct MirrorWalls {
  Array4 W;
  int nz, gz;
  int i0, j0, NY, NX;      // the columns: [i0, i0 + NX) x [j0, j0 + NY)
  double tangential_sign;  // -1 no-slip, +1 free-slip
  double gdz;              // g_eff dz: the ghost pressure continues the hydrostatic profile

  KOKKOS_INLINE_FUNCTION void operator()(const long idx) const {
    long r = idx;
    const int i = i0 + int(r % NX);
    r /= NX;
    const int j = j0 + int(r % NY);
    r /= NY;
    const int layer = int(r % gz);
    r /= gz;
    const bool top = r > 0;
    // ghost index and its mirror image across the wall face
    const int kg = top ? gz + nz + layer : gz - 1 - layer;
    const int km = top ? gz + nz - 1 - layer : gz + layer;
    for (int v = 0; v < kNPrim; ++v) W(v, kg, j, i) = W(v, km, j, i);
    W(PVZ, kg, j, i) = -W(PVZ, km, j, i);
    W(PVX, kg, j, i) = tangential_sign * W(PVX, km, j, i);
    W(PVY, kg, j, i) = tangential_sign * W(PVY, km, j, i);
    // Discretely hydrostatic ghost pressure, (p_g - p_m)/dz = -n g_eff across the wall, so a layer
    // at rest sees no pressure deviation at the wall (no spurious wall jets). Kept positive.
    const double pm = W(PP, km, j, i), dist = double(2 * layer + 1);
    const double pg = pm + (top ? -1.0 : 1.0) * dist * gdz * W(PN, km, j, i);
    W(PP, kg, j, i) = dmax(pg, 0.25 * pm);
  }
};

}  // namespace

void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff) {
  fill_wall_ghosts(W, grid, walls, g_eff, Box{0, 0, 0, grid.NX(), grid.NY(), 1});
}

void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff, const Box& c) {
  if (grid.gz == 0 || c.ni == 0 || c.nj == 0) return;
  MirrorWalls k{
      W, grid.nz, grid.gz, c.i0, c.j0, c.nj, c.ni, walls.slip == WallSlip::no_slip ? -1.0 : 1.0, g_eff * grid.dz};
  Kokkos::parallel_for("wall_ghosts", Policy(0, 2L * grid.gz * c.nj * c.ni), k);
}

}  // namespace granhydro
