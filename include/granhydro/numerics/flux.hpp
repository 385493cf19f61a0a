#pragma once
// Face fluxes. The inviscid part (MUSCL reconstruction + HLL or Rusanov with the granular EOS) is
// written into Fields::F[dir]; the Navier-Stokes part (stress tensor with mu, lambda and the heat
// flux -kappa grad T, second-order centred at faces) is added onto the same arrays, so a single
// divergence updates the cells and the walls are flux boundaries. W's ghosts must be filled.
#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

struct FluxParams {
  Granular granular;
  Limiter limiter = Limiter::mc;
  Riemann riemann = Riemann::hll;
  WallRules walls;      // what the wall faces do (WallRules::of(cfg.walls, z_walls))
  bool z_walls = true;  // plate and ceiling present (false: periodic in z)
  double g_eff = 0.0;   // effective gravity at the stage time (hydrostatic reconstruction in z)
  // true: the viscous flux is added onto the inviscid one (one unsplit stage); false: it is the
  // whole flux (a parabolic sub-step of the split scheme), with no mass flux.
  bool add_to_inviscid = true;
};

// F[dir] = inviscid flux on every interior face normal to dir.
void inviscid_flux(const Fields& f, int dir, const FluxParams& p);
// The same on a box of those faces only (a part of f.grid.faces(dir); mesh/halo_split.hpp).
void inviscid_flux(const Fields& f, int dir, const FluxParams& p, const Box& faces);
// F[2] at the plate and ceiling faces only = their inviscid flux (the wall pressure): the bound a
// parabolic sub-step's wall rule needs (viscous_flux with !add_to_inviscid). No-op without walls.
void inviscid_wall_flux(const Fields& f, const FluxParams& p);
// F[dir] += viscous stress and heat flux on every interior face normal to dir (or = when
// !p.add_to_inviscid). At a wall face the normal momentum flux is clipped at >= 0 either way.
void viscous_flux(const Fields& f, int dir, const FluxParams& p);
void viscous_flux(const Fields& f, int dir, const FluxParams& p, const Box& faces);  // on a box of them

}  // namespace granhydro
