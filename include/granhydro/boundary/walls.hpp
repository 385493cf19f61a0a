#pragma once
// Plate (z = 0) and ceiling (z = Lz): impenetrable walls at rest in the container frame.
// The ghost cells mirror the first interior cells so that centred viscous and heat stencils see
// the wall condition: u_z odd (impenetrable); u_x, u_y odd (no-slip) or even (free-slip); T, n even
// (adiabatic; the inelastic-wall sink is a flux imposed at the wall face by the flux kernel); the
// ghost pressure continues the hydrostatic profile.
// The inviscid wall flux is computed at the wall face itself (numerics/flux), hydrostatically
// balanced, so these ghosts never enter a Riemann problem.
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

// g_eff: effective gravity at the time the ghosts are for (the ghost pressure is hydrostatic).
void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff);
// The same for the columns (i, j) of `columns` only (k0, nk unused; mesh/halo_split.hpp), and the
// variables of r only.
void fill_wall_ghosts(const Array4& W, const Grid& grid, const WallConfig& walls, double g_eff, const Box& columns,
                      PrimRange r = {});

}  // namespace granhydro
