#include "granhydro/numerics/flux.hpp"

#include <cmath>

#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/reconstruct.hpp"
#include "granhydro/numerics/stencil.hpp"

namespace granhydro {
namespace {

struct FaceState {
  double n, u[3], T, p, c;
};

// Physical flux along D of a face state, and its conserved vector.
template <int D>
KOKKOS_INLINE_FUNCTION void physical_flux(const FaceState& s, double F[kNCons], double U[kNCons]) {
  const double un = s.u[D];
  const double E = 0.5 * s.n * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]) + 1.5 * s.n * s.T;
  U[IDN] = s.n;
  U[IMX] = s.n * s.u[0];
  U[IMY] = s.n * s.u[1];
  U[IMZ] = s.n * s.u[2];
  U[IEN] = E;
  F[IDN] = s.n * un;
  F[IMX] = s.n * s.u[0] * un;
  F[IMY] = s.n * s.u[1] * un;
  F[IMZ] = s.n * s.u[2] * un;
  F[IMX + D] += s.p;
  F[IEN] = (E + s.p) * un;
}

// Reconstruct the state on one side of the face between cells -1 and 0 (offsets along D).
// side = -1: from cell -1 (the face is its upper face); side = +1: from cell 0 (its lower face).
// Near hydrostatic balance (z with gravity), p and T are reconstructed and n follows from the EOS:
// p is extrapolated along the local hydrostatic profile (dp/dz = -n g_eff) and only its deviation
// is limited, so a layer at rest in discrete equilibrium sees identical states on both sides of
// every face (well balanced). Elsewhere it is plain MUSCL on (n, u, T, p).
template <int D>
KOKKOS_INLINE_FUNCTION FaceState reconstruct(const Array4& W, int k, int j, int i, int side, const Granular& g,
                                             Limiter lim, double gdz, bool wall = false) {
  const int c = side < 0 ? -1 : 0;  // the cell the state comes from
  const double h = side < 0 ? 0.5 : -0.5;  // face offset from its centre, in cells
  FaceState s;
  for (int m = 0; m < 3; ++m) {
    const double um = at<D>(W, PVX + m, k, j, i, c - 1), u0 = at<D>(W, PVX + m, k, j, i, c),
                 up = at<D>(W, PVX + m, k, j, i, c + 1);
    s.u[m] = u0 + h * limited_slope(u0 - um, up - u0, lim);
  }
  const double Tm = at<D>(W, PT, k, j, i, c - 1), T0 = at<D>(W, PT, k, j, i, c), Tp = at<D>(W, PT, k, j, i, c + 1);
  s.T = T0 + h * limited_slope(T0 - Tm, Tp - T0, lim);
  const double nm = at<D>(W, PN, k, j, i, c - 1), n0 = at<D>(W, PN, k, j, i, c), np = at<D>(W, PN, k, j, i, c + 1);
  const double pm = at<D>(W, PP, k, j, i, c - 1), p0 = at<D>(W, PP, k, j, i, c), pp = at<D>(W, PP, k, j, i, c + 1);
  const double p_plain = p0 + h * limited_slope(p0 - pm, pp - p0, lim);
  double theta = 0.0, p_balanced = 0.0;
  if constexpr (D == 2) {
    // Hydrostatic pressure drops to the neighbours, and the deviations of the actual differences
    // from them.
    const double hm = 0.5 * gdz * (n0 + nm), hp = 0.5 * gdz * (n0 + np);
    const double dm = (p0 - pm) + hm, dp = (pp - p0) + hp;
    p_balanced = p0 - h * gdz * n0 + h * limited_slope(dm, dp, lim);
    // Extrapolating along the hydrostatic profile is right only near equilibrium: in free fall
    // (the flying layer) it would hold dense cells up against gravity and feed a grid-scale
    // clustering instability. So blend by how close the cell is to balance,
    // r = |deviation| / |hydrostatic drop|: fully balanced for r <= 0.1, plain MUSCL for r >= 0.3.
    const double hmax = dmax(dabs(hm), dabs(hp));
    const double r = hmax > 0.0 ? dmax(dabs(dm), dabs(dp)) / hmax : 1.0;
    theta = dmin(dmax((0.3 - r) / 0.2, 0.0), 1.0);
  }
  if (theta == 0.0) {
    // Plain MUSCL on (n, u, T, p), each limited on its own: no EOS evaluation per face (the cell
    // values came from it), which halves the cost of the kernel. The flux stays exact for
    // uniform states, so the scheme stays consistent and conservative.
    s.n = n0 + h * limited_slope(n0 - nm, np - n0, lim);
    s.p = p_plain;
  } else {
    // An extrapolation below a quarter of the cell pressure means the pressure scale height is
    // not resolved: keep positivity there.
    s.p = dmax(theta * p_balanced + (1.0 - theta) * p_plain, 0.25 * p0);
    s.n = g.density_from_pressure(s.p, s.T, n0);
    // n follows from separately limited p and T, so it is not bounded by its neighbours by
    // itself. Bound it by the two cells of the face (in discrete equilibrium it already lies
    // between them); this keeps the mass flux positivity-preserving. Wall faces carry no mass and
    // their outside cell is a mirror: only a loose bound there.
    const double nn = at<D>(W, PN, k, j, i, side < 0 ? 0 : -1);  // the cell across the face
    const double lo = wall ? 0.5 * n0 : dmin(n0, nn), hi = wall ? 2.0 * n0 : dmax(n0, nn);
    s.n = dmin(dmax(s.n, lo), hi);
  }
  // Wave-speed bound of the Riemann solver: the granular sound speed of the cell the state comes
  // from (Davis bounds then use both cells of the face).
  s.c = at<D>(W, PC, k, j, i, c);
  return s;
}

template <int D>
KOKKOS_INLINE_FUNCTION void riemann_flux(const FaceState& L, const FaceState& R, Riemann rs, double F[kNCons]) {
  double FL[kNCons], FR[kNCons], UL[kNCons], UR[kNCons];
  physical_flux<D>(L, FL, UL);
  physical_flux<D>(R, FR, UR);
  if (rs == Riemann::rusanov) {
    const double S = dmax(dabs(L.u[D]) + L.c, dabs(R.u[D]) + R.c);
    for (int v = 0; v < kNCons; ++v) F[v] = 0.5 * (FL[v] + FR[v]) - 0.5 * S * (UR[v] - UL[v]);
    return;
  }
  const double SL = dmin(L.u[D] - L.c, R.u[D] - R.c);
  const double SR = dmax(L.u[D] + L.c, R.u[D] + R.c);
  if (SL >= 0.0) {
    for (int v = 0; v < kNCons; ++v) F[v] = FL[v];
  } else if (SR <= 0.0) {
    for (int v = 0; v < kNCons; ++v) F[v] = FR[v];
  } else {
    const double inv = 1.0 / (SR - SL);
    for (int v = 0; v < kNCons; ++v) F[v] = (SR * FL[v] - SL * FR[v] + SL * SR * (UR[v] - UL[v])) * inv;
  }
}

template <int D>
struct InviscidFlux {
  Array4 W, F;
  Box faces;
  Granular g;
  Limiter lim;
  Riemann rs;
  double gdz;       // g_eff dz in z, 0 otherwise
  int kbot, ktop;   // array index of the plate and ceiling faces; -1 when periodic

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    double flux[kNCons];
    if (D == 2 && (k == kbot || k == ktop)) {
      // Wall face: the outside state mirrors the inside one (u_n reversed). The exact Riemann
      // fluxes of mass, energy and tangential momentum vanish there; the normal momentum flux is
      // the wall pressure, which includes the impact of incoming material and cannot be negative.
      const bool bottom = k == kbot;
      FaceState in = reconstruct<D>(W, k, j, i, bottom ? +1 : -1, g, lim, gdz, true);
      FaceState out = in;
      out.u[2] = -in.u[2];
      riemann_flux<D>(bottom ? out : in, bottom ? in : out, rs, flux);
      for (int v = 0; v < kNCons; ++v) F(v, k, j, i) = 0.0;
      F(IMZ, k, j, i) = dmax(flux[IMZ], 0.0);
      return;
    }
    const FaceState L = reconstruct<D>(W, k, j, i, -1, g, lim, gdz);
    const FaceState R = reconstruct<D>(W, k, j, i, +1, g, lim, gdz);
    riemann_flux<D>(L, R, rs, flux);
    for (int v = 0; v < kNCons; ++v) F(v, k, j, i) = flux[v];
  }
};

template <int D>
void launch_inviscid(const Fields& f, const FluxParams& p) {
  const Grid& gr = f.grid;
  const bool walls = D == 2 && p.z_walls;
  InviscidFlux<D> k{f.W, f.F[D], gr.faces(D), p.granular, p.limiter, p.riemann,
                    D == 2 ? p.g_eff * gr.dz : 0.0, walls ? gr.gz : -1, walls ? gr.gz + gr.nz : -1};
  const char* names[3] = {"inviscid_flux_x", "inviscid_flux_y", "inviscid_flux_z"};
  for_each_cell(names[D], k.faces, k);
}

// The z faces of the plate and the ceiling only: two layers of faces.
void launch_inviscid_walls(const Fields& f, const FluxParams& p) {
  const Grid& gr = f.grid;
  InviscidFlux<2> k{f.W, f.F[2], gr.faces(2), p.granular, p.limiter, p.riemann, p.g_eff * gr.dz, gr.gz,
                    gr.gz + gr.nz};
  for (const int kf : {gr.gz, gr.gz + gr.nz}) {
    Box b = gr.faces(2);
    b.k0 = kf;
    b.nk = 1;
    for_each_cell("inviscid_wall_flux", b, k);
  }
}

}  // namespace

void inviscid_wall_flux(const Fields& f, const FluxParams& p) {
  if (p.z_walls && f.grid.active(2)) launch_inviscid_walls(f, p);
}

void inviscid_flux(const Fields& f, int dir, const FluxParams& p) {
  if (dir == 0) launch_inviscid<0>(f, p);
  else if (dir == 1) launch_inviscid<1>(f, p);
  else launch_inviscid<2>(f, p);
}

}  // namespace granhydro
