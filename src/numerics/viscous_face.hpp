#pragma once
// The Navier-Stokes flux through one face: the stress, the heat flux and their wall rules. Shared by
// the face kernel (viscous_flux.cpp: every face once, into Fields::F) and the fused RKL2 stage
// (parabolic_stage.cpp: each cell's own faces, in registers), so that the two give the same bits.
//
// Fluxes at the face between cells a (offset -1 along D) and b (offset 0): -tau_Dm on momentum,
// -tau_Dm u_m + q_D on energy, with q = -kappa grad T - dufour grad n (DensityHeat: the closure has
// the density-gradient term, physics/closures.hpp; without it the term is not compiled at all).
// Normal derivatives are one-cell differences, transverse ones the mean of the two cells' centred
// differences; the coefficients are the mean of the two cells'. At the walls the mirrored ghosts
// make this the no-slip (or free-slip) and adiabatic condition; the wall rules
// (boundary/wall_faces.hpp) are applied on the wall faces. Within an RKL2 half step W(PDUF) keeps
// its value from the half step's start while n is fixed, so -dufour grad n is a fixed flux there
// (numerics/super_time_step.hpp says why).
// On the raw offsets of mesh/row_pointers.hpp, so that a host row of faces vectorises; Active: the
// active directions, so that an inactive transverse derivative is no branch but a zero.
#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/row_pointers.hpp"
#include "granhydro/numerics/flux.hpp"

namespace granhydro {

template <int D, bool DensityHeat, int Active>
struct ViscousFace {
  const double* W;
  Strides st;
  double inv_dx[3];    // 1/spacing, 0 for an inactive direction
  InelasticWall sink;  // the inelastic wall's energy sink (off: adiabatic)
  WallFaces walls;     // the plate's and the ceiling's face (boundary/wall_faces.hpp)
  Granular g;
  bool pull;  // walls.viscous_pull: skip the wall's only-pushes rule (sensitivity tests only)

  // d W(v)/dx_t at the face of the cell at offset o
  KOKKOS_FORCEINLINE_FUNCTION double grad(int v, long o, int t) const {
    const long a = v * st.sv + o, sd = st.along(D);
    if (t == D) return (W[a] - W[a - sd]) * inv_dx[D];
    if ((Active >> t & 1) == 0) return 0.0;
    const long s = st.along(t);
    const double db = W[a + s] - W[a - s];
    const double da = W[a - sd + s] - W[a - sd - s];
    return 0.25 * (da + db) * inv_dx[t];
  }
  // the mean of the two cells of the face
  KOKKOS_FORCEINLINE_FUNCTION double mean(int v, long o) const {
    const long a = v * st.sv + o;
    return 0.5 * (W[a] + W[a - st.along(D)]);
  }

  // The face below the cell at offset o (row k) added onto `flux` (what the face carries already:
  // the inviscid flux, or zeros); Wall: k is the plate's or the ceiling's face, whose rule bounds
  // the normal momentum flux by `inviscid_wall` (a parabolic sub-step's own inviscid wall flux; 0
  // when the flux is added onto the inviscid one, which then is in `flux`).
  template <bool Wall>
  KOKKOS_FORCEINLINE_FUNCTION void add(const int k, const long o, const double inviscid_wall,
                                       double (&flux)[kNCons]) const {
    const long sv = st.sv, sd = st.along(D);
    const double mu = mean(PMU, o), lam = mean(PLAM, o), kap = mean(PKAP, o);
    double du[3][3];  // du[m][t] = d u_m / d x_t
    GRANHYDRO_UNROLL
    for (int m = 0; m < 3; ++m) {
      GRANHYDRO_UNROLL
      for (int t = 0; t < 3; ++t) du[m][t] = grad(PVX + m, o, t);
    }
    const double div = du[0][0] + du[1][1] + du[2][2];
    double energy = 0.0;
    GRANHYDRO_UNROLL
    for (int m = 0; m < 3; ++m) {
      double tau = mu * (du[D][m] + du[m][D]);
      if (m == D) tau += (lam - (2.0 / 3.0) * mu) * div;
      const double u_face = mean(PVX + m, o);
      flux[IMX + m] -= tau;
      energy -= tau * u_face;
    }
    double q = -kap * grad(PT, o, D);
    if constexpr (DensityHeat) {
      // An adiabatic wall carries no heat at all, the density-gradient part included (the mirrored
      // ghosts make grad n zero there already; written out, as the stress work below).
      // The face coefficient is the harmonic mean of the two cells' (second order where smooth, as
      // the arithmetic one): at the edge of a layer dufour ~ T^{3/2} is largest in the near-empty
      // cell, and an arithmetic mean lets the energy it receives raise its own coefficient
      // (runaway heating of a cell with no heat capacity); the harmonic mean stays below twice
      // the smaller of the two (docs/numerics.md).
      const double da = W[PDUF * sv + o - sd], db = W[PDUF * sv + o];
      const double duf = da + db > 0.0 ? 2.0 * da * db / (da + db) : 0.0;
      if (!Wall) q -= duf * grad(PN, o, D);
    }
    if constexpr (Wall) {
      // The wall only pushes and does no work (boundary/wall_faces.hpp): the total normal momentum
      // flux (the inviscid wall pressure plus the viscous normal stress -(lambda + 4mu/3) du_z/dz)
      // is clipped at >= 0, and no stress-work flux goes through it (the mirrored ghosts make it
      // zero already; written out so the clip cannot change it).
      if (!pull) flux[IMZ] = wall_viscous_normal_flux(inviscid_wall, flux[IMZ]);
      energy = 0.0;
      if (sink.on) {
        const long in = k == walls.plate ? o : o - sd;  // the cell inside
        const double out = sink.energy_flux(g, W[PN * sv + in], W[PT * sv + in]);
        q = k == walls.plate ? -out : out;
      }
    }
    flux[IEN] += energy + q;
  }
};

// Direction D's faces of W's grid with the run's wall rules (the plate's and the ceiling's only on
// z faces with walls).
template <int D, bool DensityHeat, int Active>
ViscousFace<D, DensityHeat, Active> viscous_face(const Array4& W, const Grid& gr, const FluxParams& p) {
  const bool walls = D == 2 && p.z_walls;
  return {W.data(),
          Strides::of(W),
          {gr.active(0) ? 1.0 / gr.dx : 0.0, gr.active(1) ? 1.0 / gr.dy : 0.0, gr.active(2) ? 1.0 / gr.dz : 0.0},
          walls ? p.walls.sink : InelasticWall{},
          walls ? WallFaces::of(gr, true) : WallFaces{},
          p.granular,
          p.walls.pull};
}

}  // namespace granhydro
