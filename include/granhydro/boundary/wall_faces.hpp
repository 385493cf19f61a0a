#pragma once
// The plate (z = 0) and the ceiling (z = Lz) as flux boundaries: everything a flux kernel does at a
// wall face, in one place (the ghosts are boundary/walls.hpp). Walls are impenetrable and at rest
// in the container frame (boundary/plate.hpp), and frictionless grains slide on them freely or not
// (walls.slip), so across a wall face
// - no mass, energy or tangential momentum is carried by the inviscid flux: the outside state is
//   the mirror of the inside one (u_z reversed) and the Riemann flux between them leaves only the
//   wall pressure, which includes the impact of incoming material;
// - the wall only pushes: the total normal momentum flux (inviscid plus viscous) is >= 0, or a
//   layer lifting off the plate would be pulled back by its own viscous stress (docs/numerics.md;
//   walls.viscous_pull = true switches this rule off, for the sensitivity study only);
// - the wall does no work, whatever force it exerts: no stress-work flux;
// - an inelastic wall (walls.thermal = "inelastic", brief §4) takes the energy flux
//   (1 - e_w^2) g0 n T sqrt(T / 2 pi) out of the cell next to it;
// - the tangential velocity of the ghosts is the mirrored one's, reversed on a no-slip wall (the
//   centred stress then sees u_t = 0 at the face) and kept on a free-slip one (no wall shear).
// WallRules (at the end) holds these rules of one run, from [walls], and is all a kernel carries.
#include <cmath>

#include "granhydro/compat.hpp"
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

// Where the wall faces are: array index k of the plate's and the ceiling's face (-1 without walls,
// i.e. periodic in z or a single cell in z).
struct WallFaces {
  int plate = -1, ceiling = -1;

  static WallFaces of(const Grid& g, bool z_walls) {
    const bool on = z_walls && g.active(2);
    return {on ? g.gz : -1, on ? g.gz + g.nz : -1};
  }
  KOKKOS_INLINE_FUNCTION bool at(int k) const { return k == plate || k == ceiling; }
};

// The inviscid flux through a wall face, from the Riemann flux between the cell's state and its
// mirror: the wall pressure alone, clipped at >= 0.
KOKKOS_INLINE_FUNCTION void wall_inviscid_flux(const double riemann[kNCons], double flux[kNCons]) {
  const double pressure = dmax(riemann[IMZ], 0.0);
  for (int v = 0; v < kNCons; ++v) flux[v] = 0.0;
  flux[IMZ] = pressure;
}

// The viscous normal momentum flux a wall face may carry on top of the inviscid one: the total is
// clipped at >= 0, max(inviscid + viscous, 0) - inviscid (the viscous pull may cancel the pressure,
// never exceed it). The same rule serves the unsplit step (inviscid = 0 there: the clip then acts on
// the sum already in F) and a parabolic sub-step, which owns the viscous part only.
KOKKOS_INLINE_FUNCTION double wall_viscous_normal_flux(double inviscid, double viscous) {
  return dmax(inviscid + viscous, 0.0) - inviscid;
}

// The inelastic wall's energy sink.
struct InelasticWall {
  bool on = false;
  double coeff = 0.0;  // (1 - e_w^2) / sqrt(2 pi)

  static InelasticWall of(const WallConfig& w, bool z_walls) {
    const bool on = z_walls && w.thermal == WallThermal::inelastic;
    return {on, on ? (1.0 - w.e_wall * w.e_wall) / std::sqrt(2.0 * kPi) : 0.0};
  }
  // The energy flux into the wall (> 0) from the cell next to it, with (n, T).
  KOKKOS_INLINE_FUNCTION double energy_flux(const Granular& g, double n, double T) const {
    return coeff * g.g0(g.volume_fraction(n)) * n * T * kmath::sqrt(T);
  }
};

// The wall rules of a run, from [walls]: what the flux kernels and the wall ghosts read of it.
struct WallRules {
  InelasticWall sink;            // the inelastic wall's energy sink (off: adiabatic, or no walls)
  bool pull = false;             // walls.viscous_pull: the wall may pull (sensitivity study only)
  double tangential_sign = 1.0;  // ghost u_x, u_y over the mirrored cell's: -1 no-slip, +1 free-slip

  // z_walls: the plate and the ceiling are there (false: periodic in z, so no sink)
  static WallRules of(const WallConfig& w, bool z_walls) {
    return {InelasticWall::of(w, z_walls), w.viscous_pull, w.slip == WallSlip::no_slip ? -1.0 : 1.0};
  }
};

}  // namespace granhydro
