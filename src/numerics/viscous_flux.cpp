// The Navier-Stokes part of the face fluxes, every face of a box once (the face: viscous_face.hpp).
#include <cmath>

#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/flux.hpp"
#include "viscous_face.hpp"

namespace granhydro {
namespace {

// Every face of a box once, into F[D] (the face itself: viscous_face.hpp). Add: onto the inviscid
// flux (the unsplit step), or the whole flux (a parabolic sub-step), as a template argument: a
// runtime choice there is a conditional load, which keeps gcc from vectorising the row.
template <int D, bool DensityHeat, int Active, bool Add>
struct ViscousFlux {
  ViscousFace<D, DensityHeat, Active> face;
  double* F;

  template <bool Wall>
  KOKKOS_FORCEINLINE_FUNCTION void at(const int k, const long o) const {
    const long sv = face.st.sv;
    // A parabolic sub-step finds the inviscid wall flux of its state at the wall faces
    // (inviscid_wall_flux): the bound of the wall rule. Everything else starts from zero.
    const double inviscid_wall = !Add && Wall ? F[IMZ * sv + o] : 0.0;
    double flux[kNCons];
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) flux[v] = Add ? F[v * sv + o] : 0.0;
    face.template add<Wall>(k, o, inviscid_wall, flux);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) F[v * sv + o] = flux[v];
  }

  // Device backends: one face per thread.
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    if (D == 2 && face.walls.at(k))
      at<true>(k, face.st.cell(k, j, i));
    else
      at<false>(k, face.st.cell(k, j, i));
  }

  // Host backends: a row of faces, vectorised (each face writes only its own fluxes); a wall row
  // (z, k fixed along it) with the wall rules.
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1) const {
    const ViscousFlux self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long o0 = face.st.cell(k, j, 0);
    if (D == 2 && face.walls.at(k)) {
      for (int i = i0; i < i1; ++i) self.template at<true>(k, o0 + i);
      return;
    }
    GRANHYDRO_IVDEP
    for (int i = i0; i < i1; ++i) self.template at<false>(k, o0 + i);
  }
};

template <int D, bool DensityHeat, int Active, bool Add>
void launch_viscous(const Fields& f, const FluxParams& p, const Box& faces) {
  const Grid& gr = f.grid;
  const ViscousFlux<D, DensityHeat, Active, Add> flux{viscous_face<D, DensityHeat, Active>(f.W, gr, p), f.F[D].data()};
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
