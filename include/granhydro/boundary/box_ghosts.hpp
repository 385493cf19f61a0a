#pragma once
// Every ghost cell of a box that is one domain (no MPI neighbours), in one launch: the periodic
// images in x and y and, in z, the wall mirror (boundary/walls.hpp) or the periodic image. Each
// ghost is taken straight from the interior cell it stands for (corners included), so the order the
// separate fills had to keep (x, then y, then z, then the walls) is not needed, and the result is
// theirs bit for bit. No index is decoded per element: a host backend walks (k, j) rows.
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

// periodic_z: z wraps too (no walls); otherwise the plate and ceiling mirror, with g_eff (the ghost
// pressure is hydrostatic). r: the variables filled.
void fill_box_ghosts(const Array4& W, const Grid& grid, bool periodic_z, const WallConfig& walls, double g_eff,
                     PrimRange r = {});

}  // namespace granhydro
