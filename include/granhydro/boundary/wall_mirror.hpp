#pragma once
// The wall ghosts' rule (boundary/walls.hpp), for one ghost cell from the cell it mirrors: shared by
// the wall fill (walls.cpp) and the whole-box fill (box_ghosts.cpp), so that both give the same
// numbers.
#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

struct WallMirror {
  double tangential_sign;  // -1 no-slip, +1 free-slip (WallRules, boundary/wall_faces.hpp)
  double gdz;              // g_eff dz: the ghost pressure continues the hydrostatic profile

  static WallMirror of(const WallConfig& walls, const Grid& g, double g_eff) {
    return {WallRules::of(walls, true).tangential_sign, g_eff * g.dz};
  }

  // Discretely hydrostatic ghost pressure, (p_g - p_m)/dz = -n g_eff across the wall, so a layer
  // at rest sees no pressure deviation at the wall (no spurious wall jets); kept positive. From the
  // mirrored cell's pressure and density, `layer` cells beyond the wall face, top: the ceiling's.
  KOKKOS_INLINE_FUNCTION double pressure(double pm, double nm, int layer, bool top) const {
    const double dist = double(2 * layer + 1);
    const double pg = pm + (top ? -1.0 : 1.0) * dist * gdz * nm;
    return dmax(pg, 0.25 * pm);
  }

  // Ghost (kg, j, i) from cell (km, jm, im), `layer` cells beyond the wall face (0: the first),
  // top: the ceiling's side; the variables of r only.
  KOKKOS_INLINE_FUNCTION void fill(const Array4& W, int kg, int j, int i, int km, int jm, int im, int layer, bool top,
                                   PrimRange r = {}) const {
    for (int v = r.from; v < r.to; ++v) W(v, kg, j, i) = W(v, km, jm, im);
    if (r.has(PVZ)) W(PVZ, kg, j, i) = -W(PVZ, km, jm, im);
    if (r.has(PVX)) W(PVX, kg, j, i) = tangential_sign * W(PVX, km, jm, im);
    if (r.has(PVY)) W(PVY, kg, j, i) = tangential_sign * W(PVY, km, jm, im);
    if (r.has(PP)) W(PP, kg, j, i) = pressure(W(PP, km, jm, im), W(PN, km, jm, im), layer, top);
  }
};

}  // namespace granhydro
