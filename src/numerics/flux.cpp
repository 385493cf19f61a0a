#include "granhydro/numerics/flux.hpp"

#include <cmath>

#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/reconstruct.hpp"
#include "granhydro/numerics/stencil.hpp"

namespace granhydro {
namespace {

// The face loops are vectorised only where the CPU has wide vectors with blends (AVX2 and up, i.e.
// a native build here): with SSE2 alone (a portable x86-64 build) the vectorised rows measured
// 1.1-1.9x slower than scalar ones, the selects of the limiter and HLL costing three instructions
// each.
#if defined(__AVX2__) || defined(__AVX512F__)
#define GRANHYDRO_FACE_LOOP GRANHYDRO_IVDEP
#else
#define GRANHYDRO_FACE_LOOP
#endif

struct FaceState {
  double n, u[3], T, p, c;
  double eos;  // 1 where n comes (or, deferred, must come) from the EOS; a double, so that the
               // vectorised z loop has one element size
};

// Physical flux along D of a face state, and its conserved vector.
template <int D>
KOKKOS_FORCEINLINE_FUNCTION void physical_flux(const FaceState& s, double F[kNCons], double U[kNCons]) {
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

// W around one face, as a pointer to the cell above it and two strides: the variable's and the
// one along D. Kokkos's View indexing converts every index to size_t, which gcc cannot follow as
// an affine function of i, so a row of View reads never vectorised; plain pointer offsets from a
// row's base can. (The debug build reads through the bounds-checked View instead.)
template <int D>
struct Column {
#if defined(KOKKOS_ENABLE_DEBUG_BOUNDS_CHECK)
  Array4 W;
  int k, j, i;
  KOKKOS_FORCEINLINE_FUNCTION Column(const Array4& W_, int k_, int j_, int i_) : W(W_), k(k_), j(j_), i(i_) {}
  KOKKOS_FORCEINLINE_FUNCTION double operator()(int v, int s) const { return at<D>(W, v, k, j, i, s); }
#else
  const double* p;
  long sv, sd;
  KOKKOS_FORCEINLINE_FUNCTION Column(const Array4& W, int k, int j, int i)
      : p(&W(0, k, j, i)), sv(long(W.stride(0))), sd(D == 0 ? 1L : long(D == 1 ? W.stride(2) : W.stride(1))) {}
  KOKKOS_FORCEINLINE_FUNCTION double operator()(int v, int s) const { return p[v * sv + s * sd]; }
#endif
};

// Reconstruct the state on one side of the face between cells -1 and 0 (offsets along D).
// side = -1: from cell -1 (the face is its upper face); side = +1: from cell 0 (its lower face).
// Near hydrostatic balance (z with gravity), p and T are reconstructed and n follows from the EOS:
// p is extrapolated along the local hydrostatic profile (dp/dz = -n g_eff) and only its deviation
// is limited, so a layer at rest in discrete equilibrium sees identical states on both sides of
// every face (well balanced). Elsewhere it is plain MUSCL on (n, u, T, p).
// Force-inlined, like everything the face loop calls: an out-of-line reconstruct returned its state
// through memory and kept the row loop from vectorising (it was 37% of the z kernel's samples).
// With defer_eos, the EOS branch is only flagged (s.eos), not taken: the host z loop vectorises
// the plain reconstruction and redoes the flagged faces (mesh rows, below).
template <int D, Limiter lim, bool defer_eos = false>
KOKKOS_FORCEINLINE_FUNCTION FaceState reconstruct(const Column<D>& w, int side, const Granular& g, double gdz,
                                                  bool wall = false) {
  const int c = side < 0 ? -1 : 0;         // the cell the state comes from
  const double h = side < 0 ? 0.5 : -0.5;  // face offset from its centre, in cells
  FaceState s;
  GRANHYDRO_UNROLL
  for (int m = 0; m < 3; ++m) {
    const double um = w(PVX + m, c - 1), u0 = w(PVX + m, c), up = w(PVX + m, c + 1);
    s.u[m] = u0 + h * limited_slope(u0 - um, up - u0, lim);
  }
  const double Tm = w(PT, c - 1), T0 = w(PT, c), Tp = w(PT, c + 1);
  s.T = T0 + h * limited_slope(T0 - Tm, Tp - T0, lim);
  const double nm = w(PN, c - 1), n0 = w(PN, c), np = w(PN, c + 1);
  const double pm = w(PP, c - 1), p0 = w(PP, c), pp = w(PP, c + 1);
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
  // Plain MUSCL on (n, u, T, p), each limited on its own: no EOS evaluation per face (the cell
  // values came from it), which halves the cost of the kernel. The flux stays exact for uniform
  // states, so the scheme stays consistent and conservative. x and y faces take only this path,
  // so their loop has no branch left.
  s.n = n0 + h * limited_slope(n0 - nm, np - n0, lim);
  s.p = p_plain;
  s.eos = D == 2 && theta != 0.0 ? 1.0 : 0.0;
  if (D == 2 && !defer_eos && theta != 0.0) {
    // An extrapolation below a quarter of the cell pressure means the pressure scale height is
    // not resolved: keep positivity there.
    s.p = dmax(theta * p_balanced + (1.0 - theta) * p_plain, 0.25 * p0);
    // The cell's chi = p0/(n0 T0) starts the inversion without a pow.
    s.n = g.density_from_pressure_near(s.p, s.T, n0, p0 / (n0 * T0));
    // n follows from separately limited p and T, so it is not bounded by its neighbours by
    // itself. Bound it by the two cells of the face (in discrete equilibrium it already lies
    // between them); this keeps the mass flux positivity-preserving. Wall faces carry no mass and
    // their outside cell is a mirror: only a loose bound there.
    const double nn = w(PN, side < 0 ? 0 : -1);  // the cell across the face
    const double lo = wall ? 0.5 * n0 : dmin(n0, nn), hi = wall ? 2.0 * n0 : dmax(n0, nn);
    s.n = dmin(dmax(s.n, lo), hi);
  }
  // Wave-speed bound of the Riemann solver: the granular sound speed of the cell the state comes
  // from (Davis bounds then use both cells of the face).
  s.c = w(PC, c);
  return s;
}

// The centred scheme's state on one side of the face (Riemann::central): cell c's own primitives,
// no reconstruction, so the face flux is the mean of the two cells' fluxes and the divergence
// (F_{i+1} - F_{i-1}) / (2 dx), BD11's "second order finite difference". No limiter and no
// hydrostatic reconstruction: a layer at rest in the MUSCL scheme's discrete balance is not quite
// at rest here (an O(dz^2) difference), and nothing bounds the states but the physical
// dissipation and the positivity fallback (docs/numerics.md).
template <int D>
KOKKOS_FORCEINLINE_FUNCTION FaceState cell_state(const Column<D>& w, int c) {
  FaceState s;
  GRANHYDRO_UNROLL
  for (int m = 0; m < 3; ++m) s.u[m] = w(PVX + m, c);
  s.n = w(PN, c);
  s.T = w(PT, c);
  s.p = w(PP, c);
  s.c = w(PC, c);
  s.eos = 0.0;
  return s;
}

// The solver is a template parameter, chosen once per launch. HLL picks its upwind or star flux
// with selects, not branches: all three are cheap, the sign of the wave speeds is unpredictable
// in a shock or at the layer's surface, and a branch-free body lets the face loop vectorise. The
// selected value is bit for bit the one the branches gave.
template <int D, Riemann rs>
KOKKOS_FORCEINLINE_FUNCTION void riemann_flux(const FaceState& L, const FaceState& R, double F[kNCons]) {
  double FL[kNCons], FR[kNCons], UL[kNCons], UR[kNCons];
  physical_flux<D>(L, FL, UL);
  physical_flux<D>(R, FR, UR);
  if constexpr (rs == Riemann::central) {
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) F[v] = 0.5 * (FL[v] + FR[v]);
  } else if constexpr (rs == Riemann::rusanov) {
    const double S = dmax(dabs(L.u[D]) + L.c, dabs(R.u[D]) + R.c);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) F[v] = 0.5 * (FL[v] + FR[v]) - 0.5 * S * (UR[v] - UL[v]);
  } else {
    const double SL = dmin(L.u[D] - L.c, R.u[D] - R.c);
    const double SR = dmax(L.u[D] + L.c, R.u[D] + R.c);
    const bool left = SL >= 0.0, right = SR <= 0.0;
    // SR > SL always (sound speeds are positive); the guard only keeps a non-selected star flux finite
    const double width = SR - SL;
    const double inv = 1.0 / (width > 0.0 ? width : 1.0);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) {
      const double star = (SR * FL[v] - SL * FR[v] + SL * SR * (UR[v] - UL[v])) * inv;
      F[v] = left ? FL[v] : (right ? FR[v] : star);
    }
  }
}

template <int D, Limiter lim, Riemann rs>
struct InviscidFlux {
  Array4 W, F;
  Granular g;
  double gdz;       // g_eff dz in z, 0 otherwise
  WallFaces walls;  // the plate's and the ceiling's face (boundary/wall_faces.hpp)

  // The state on one side of the face (side as reconstruct's): the MUSCL state, or the centred
  // scheme's cell value.
  template <bool defer_eos = false>
  KOKKOS_FORCEINLINE_FUNCTION FaceState side_state(const Column<D>& w, int side, bool wall = false) const {
    if constexpr (rs == Riemann::central)
      return cell_state(w, side < 0 ? -1 : 0);
    else
      return reconstruct<D, lim, defer_eos>(w, side, g, gdz, wall);
  }

  // The flux through the face below the cell w points at. With defer_eos (never at a wall face),
  // faces whose states need the EOS are only flagged (returns > 0), their flux left unfinished.
  template <bool defer_eos = false>
  KOKKOS_FORCEINLINE_FUNCTION double face_flux(const Column<D>& w, const int k, double flux[kNCons]) const {
    if (D == 2 && !defer_eos && walls.at(k)) {
      // Wall face: the Riemann flux between the inside state and its mirror (u_z reversed),
      // reduced to the wall pressure (boundary/wall_faces.hpp). (k is fixed along a row, so this
      // branch never mispredicts.)
      const bool bottom = k == walls.plate;
      FaceState in = side_state(w, bottom ? +1 : -1, true);
      FaceState out = in;
      out.u[2] = -in.u[2];
      double riemann[kNCons];
      riemann_flux<D, rs>(bottom ? out : in, bottom ? in : out, riemann);
      wall_inviscid_flux(riemann, flux);
      return 0.0;
    }
    const FaceState L = side_state<defer_eos>(w, -1);
    const FaceState R = side_state<defer_eos>(w, +1);
    riemann_flux<D, rs>(L, R, flux);
    return L.eos + R.eos;
  }

  // Device backends: one face per thread.
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    double flux[kNCons];
    face_flux(Column<D>(W, k, j, i), k, flux);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) F(v, k, j, i) = flux[v];
  }

  // Host backends: a row of faces from row pointers, so that every access is affine in i and the
  // loop carries no dependence (each face writes only its own fluxes). x and y rows vectorise as
  // they are. In z, the EOS inversion (a loop with pows) would keep the whole row scalar: so each
  // chunk of a row is first done with the plain reconstruction, vectorised, flagging the faces
  // whose states need the EOS, and only those are then redone in full. Wall rows stay scalar.
  KOKKOS_FORCEINLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1) const {
#if defined(KOKKOS_ENABLE_DEBUG_BOUNDS_CHECK)
    for (int i = i0; i < i1; ++i) (*this)(k, j, i);
#else
    const Column<D> w0(W, k, j, 0);
    double* const f0 = &F(0, k, j, 0);
    const long fv = long(F.stride(0));
    if constexpr (D == 2) {
      if (walls.at(k)) {
        for (int i = i0; i < i1; ++i) store(w0, f0, fv, k, i);
        return;
      }
      // A local copy of the kernel: the stores to f0 cannot alias it, so gdz and the model's
      // parameters stay in registers (read through this, the compiler reloads them every face).
      const InviscidFlux self = *this;
      constexpr int kChunk = 64;
      for (int c0 = i0; c0 < i1; c0 += kChunk) {
        const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
        double redo[kChunk];  // 1 where the face must be redone (double: one element size in the loop)
        GRANHYDRO_FACE_LOOP
        for (int i = c0; i < c1; ++i) {
          Column<D> w = w0;
          w.p += i;
          double flux[kNCons];
          redo[i - c0] = self.template face_flux<true>(w, k, flux);
          GRANHYDRO_UNROLL
          for (int v = 0; v < kNCons; ++v) f0[v * fv + i] = flux[v];
        }
        for (int i = c0; i < c1; ++i)
          if (redo[i - c0] != 0.0) store(w0, f0, fv, k, i);
      }
    } else {
      GRANHYDRO_FACE_LOOP
      for (int i = i0; i < i1; ++i) store(w0, f0, fv, k, i);
    }
#endif
  }

  // The complete flux of face i of a row into the row's flux arrays.
  KOKKOS_FORCEINLINE_FUNCTION void store(const Column<D>& w0, double* const f0, const long fv, const int k,
                                         const int i) const {
    Column<D> w = w0;
    w.p += i;
    double flux[kNCons];
    face_flux(w, k, flux);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) f0[v * fv + i] = flux[v];
  }
};

template <int D, Limiter lim, Riemann rs>
void launch_inviscid(const Fields& f, const FluxParams& p, const Box& faces) {
  const Grid& gr = f.grid;
  const InviscidFlux<D, lim, rs> flux{f.W, f.F[D], p.granular, D == 2 ? p.g_eff * gr.dz : 0.0,
                                      D == 2 ? WallFaces::of(gr, p.z_walls) : WallFaces{}};
  const char* names[3] = {"inviscid_flux_x", "inviscid_flux_y", "inviscid_flux_z"};
  for_each_row(names[D], faces, flux);
}

// Limiter and solver become template parameters here, once per launch (AthenaK's dispatch).
template <int D>
void launch_inviscid(const Fields& f, const FluxParams& p, const Box& faces) {
  const bool mc = p.limiter == Limiter::mc, hll = p.riemann == Riemann::hll;
  if (p.riemann == Riemann::central)  // no reconstruction: the limiter is not used
    launch_inviscid<D, Limiter::mc, Riemann::central>(f, p, faces);
  else if (mc && hll)
    launch_inviscid<D, Limiter::mc, Riemann::hll>(f, p, faces);
  else if (mc)
    launch_inviscid<D, Limiter::mc, Riemann::rusanov>(f, p, faces);
  else if (hll)
    launch_inviscid<D, Limiter::minmod, Riemann::hll>(f, p, faces);
  else
    launch_inviscid<D, Limiter::minmod, Riemann::rusanov>(f, p, faces);
}

// The z faces of the plate and the ceiling only: two layers of faces, one face per iteration.
template <Limiter lim, Riemann rs>
void launch_inviscid_walls(const Fields& f, const FluxParams& p) {
  const Grid& gr = f.grid;
  const WallFaces walls = WallFaces::of(gr, true);
  const InviscidFlux<2, lim, rs> flux{f.W, f.F[2], p.granular, p.g_eff * gr.dz, walls};
  for (const int kf : {walls.plate, walls.ceiling}) {
    Box b = gr.faces(2);
    b.k0 = kf;
    b.nk = 1;
    for_each_cell("inviscid_wall_flux", b, flux);
  }
}

void launch_inviscid_walls(const Fields& f, const FluxParams& p) {
  const bool mc = p.limiter == Limiter::mc, hll = p.riemann == Riemann::hll;
  if (p.riemann == Riemann::central)
    launch_inviscid_walls<Limiter::mc, Riemann::central>(f, p);
  else if (mc && hll)
    launch_inviscid_walls<Limiter::mc, Riemann::hll>(f, p);
  else if (mc)
    launch_inviscid_walls<Limiter::mc, Riemann::rusanov>(f, p);
  else if (hll)
    launch_inviscid_walls<Limiter::minmod, Riemann::hll>(f, p);
  else
    launch_inviscid_walls<Limiter::minmod, Riemann::rusanov>(f, p);
}

}  // namespace

void inviscid_wall_flux(const Fields& f, const FluxParams& p) {
  if (p.z_walls && f.grid.active(2)) launch_inviscid_walls(f, p);
}

void inviscid_flux(const Fields& f, int dir, const FluxParams& p) { inviscid_flux(f, dir, p, f.grid.faces(dir)); }

void inviscid_flux(const Fields& f, int dir, const FluxParams& p, const Box& faces) {
  if (dir == 0)
    launch_inviscid<0>(f, p, faces);
  else if (dir == 1)
    launch_inviscid<1>(f, p, faces);
  else
    launch_inviscid<2>(f, p, faces);
}

}  // namespace granhydro
