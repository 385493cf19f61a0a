// The Navier-Stokes part of the face fluxes: stress, heat flux and their wall conditions.
#include <cmath>

#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/mesh/row_pointers.hpp"
#include "granhydro/numerics/flux.hpp"

namespace granhydro {
namespace {

// Navier-Stokes fluxes at the face between cells a (offset -1 along D) and b (offset 0):
// -tau_Dm on momentum, -tau_Dm u_m + q_D on energy, with q = -kappa grad T - dufour grad n
// (DensityHeat: the closure has the density-gradient term, physics/closures.hpp; without it the
// term is not compiled at all). Normal derivatives are one-cell differences, transverse ones the
// mean of the two cells' centred differences; the coefficients are the mean of the two cells'. At
// the walls the mirrored ghosts make this the no-slip (or free-slip) and adiabatic condition; the
// wall rules (boundary/wall_faces.hpp) are applied on the wall faces. Within an RKL2 half step
// W(PDUF) keeps its value from the half step's start while n is fixed, so -dufour grad n is a
// fixed flux there (numerics/super_time_step.hpp says why).
// On the raw offsets of mesh/row_pointers.hpp, so that a host row of faces vectorises; Active:
// the active directions, so that an inactive transverse derivative is no branch but a zero; Add:
// onto the inviscid flux (the unsplit step), or the whole flux (a parabolic sub-step). (A runtime
// choice there is a conditional load, which keeps gcc from vectorising the row.)
template <int D, bool DensityHeat, int Active, bool Add>
struct ViscousFlux {
  const double* W;
  double* F;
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

  // The face below the cell at offset o (row k); Wall: k is the plate's or the ceiling's face.
  template <bool Wall>
  KOKKOS_FORCEINLINE_FUNCTION void face(const int k, const long o) const {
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
    // A parabolic sub-step finds the inviscid wall flux of its state at the wall faces
    // (inviscid_wall_flux): the bound of the wall rule below. Everything else starts from zero.
    const double inviscid_wall = !Add && Wall ? F[IMZ * sv + o] : 0.0;
    double flux[kNCons];
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) flux[v] = Add ? F[v * sv + o] : 0.0;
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
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) F[v * sv + o] = flux[v];
  }

  // Device backends: one face per thread.
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    if (D == 2 && walls.at(k))
      face<true>(k, st.cell(k, j, i));
    else
      face<false>(k, st.cell(k, j, i));
  }

  // Host backends: a row of faces, vectorised (each face writes only its own fluxes); a wall row
  // (z, k fixed along it) with the wall rules.
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1) const {
    const ViscousFlux self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long o0 = st.cell(k, j, 0);
    if (D == 2 && walls.at(k)) {
      for (int i = i0; i < i1; ++i) self.template face<true>(k, o0 + i);
      return;
    }
    GRANHYDRO_IVDEP
    for (int i = i0; i < i1; ++i) self.template face<false>(k, o0 + i);
  }
};

template <int D, bool DensityHeat, int Active, bool Add>
void launch_viscous(const Fields& f, const FluxParams& p, const Box& faces) {
  const Grid& gr = f.grid;
  const bool walls = D == 2 && p.z_walls;
  const ViscousFlux<D, DensityHeat, Active, Add> flux{
      f.W.data(),
      f.F[D].data(),
      Strides::of(f.W),
      {gr.active(0) ? 1.0 / gr.dx : 0.0, gr.active(1) ? 1.0 / gr.dy : 0.0, gr.active(2) ? 1.0 / gr.dz : 0.0},
      walls ? p.walls.sink : InelasticWall{},
      walls ? WallFaces::of(gr, true) : WallFaces{},
      p.granular,
      p.walls.pull};
  const char* names[3] = {"viscous_flux_x", "viscous_flux_y", "viscous_flux_z"};
  for_each_row(names[D], faces, flux);
}

template <int D, bool DensityHeat>
void launch_viscous(const Fields& f, const FluxParams& p, const Box& faces) {
  with_active_mask(f.grid, [&](auto mask) {
    constexpr int m = decltype(mask)::value;
    if constexpr ((m >> D & 1) != 0) {
      if (p.add_to_inviscid)
        launch_viscous<D, DensityHeat, m, true>(f, p, faces);
      else
        launch_viscous<D, DensityHeat, m, false>(f, p, faces);
    }
  });
}

template <bool DensityHeat>
void launch_viscous_along(const Fields& f, int dir, const FluxParams& p, const Box& faces) {
  if (dir == 0)
    launch_viscous<0, DensityHeat>(f, p, faces);
  else if (dir == 1)
    launch_viscous<1, DensityHeat>(f, p, faces);
  else
    launch_viscous<2, DensityHeat>(f, p, faces);
}

}  // namespace

void viscous_flux(const Fields& f, int dir, const FluxParams& p) { viscous_flux(f, dir, p, f.grid.faces(dir)); }

void viscous_flux(const Fields& f, int dir, const FluxParams& p, const Box& faces) {
  // The closure decides, once per launch, whether the heat flux has a density-gradient part.
  if (p.granular.has_density_heat_flux())
    launch_viscous_along<true>(f, dir, p, faces);
  else
    launch_viscous_along<false>(f, dir, p, faces);
}

}  // namespace granhydro
