#include "granhydro/boundary/box_ghosts.hpp"

#include "granhydro/boundary/wall_mirror.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {
// A named namespace, not an anonymous one: a CUDA build never calls row(), and nvcc warns about an
// unreferenced member of a class with internal linkage.
namespace box_ghost_kernels {

struct BoxGhosts {
  Array4 W;
  int n[3], g[3];  // interior cells and ghost widths, x, y, z
  bool walls;      // z: mirrored at the plate and the ceiling (else periodic)
  WallMirror rule;
  PrimRange vars;  // the variables filled

  // The interior index a ghost index along d stands for (an interior index stands for itself).
  KOKKOS_INLINE_FUNCTION int image(int c, int d) const {
    return c < g[d] ? c + n[d] : (c >= g[d] + n[d] ? c - n[d] : c);
  }

  // Ghost (k, j, i) (no-op for an interior cell).
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    const int js = image(j, 1), is = image(i, 0);
    const bool z_ghost = k < g[2] || k >= g[2] + n[2];
    if (z_ghost && walls) {
      const bool top = k >= g[2] + n[2];
      const int layer = top ? k - g[2] - n[2] : g[2] - 1 - k;
      const int km = top ? g[2] + n[2] - 1 - layer : g[2] + layer;
      rule.fill(W, k, j, i, km, js, is, layer, top, vars);
      return;
    }
    const int ks = image(k, 2);
    if (ks == k && js == j && is == i) return;
    for (int v = vars.from; v < vars.to; ++v) W(v, k, j, i) = W(v, ks, js, is);
  }

  // Host backends: a (k, j) row, as copies of whole source rows (vectorised), then the rule's
  // changes of the mirrored variables; an interior row has only its x ghosts to fill. The same
  // numbers as operator() cell by cell.
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int, const int) const {
    const bool z_ghost = k < g[2] || k >= g[2] + n[2];
    const int js = image(j, 1);
    const bool top = k >= g[2] + n[2];
    const int layer = top ? k - g[2] - n[2] : g[2] - 1 - k;
    const int ks = z_ghost && walls ? (top ? g[2] + n[2] - 1 - layer : g[2] + layer) : image(k, 2);
    const long sv = long(W.stride(0));
    double* const dst = &W(0, k, j, 0);
    const double* const src = &W(0, ks, js, 0);
    const int nx = n[0], gx = g[0];
    const PrimRange r = vars;
    if (ks == k && js == j) {  // an interior row
      for (int v = r.from; v < r.to; ++v)
        for (int c = 0; c < gx; ++c) {
          dst[v * sv + c] = dst[v * sv + c + nx];
          dst[v * sv + gx + nx + c] = dst[v * sv + gx + c];
        }
      return;
    }
    const int NX = nx + 2 * gx;
    for (int v = r.from; v < r.to; ++v) {
      double* const d = dst + v * sv;
      const double* const q = src + v * sv;
      GRANHYDRO_IVDEP
      for (int i = gx; i < gx + nx; ++i) d[i] = q[i];
      for (int c = 0; c < gx; ++c) {
        d[c] = q[c + nx];
        d[gx + nx + c] = q[gx + c];
      }
    }
    if (!(z_ghost && walls)) return;
    // The wall rule (boundary/wall_mirror.hpp) on the copied row, from the source row: each of its
    // variables that the range has, a vectorised loop each.
    const double sign = rule.tangential_sign;
    const double signs[3] = {sign, sign, -1.0};  // u_x, u_y tangential; u_z odd
    for (int m = 0; m < 3; ++m) {
      if (!r.has(PVX + m)) continue;
      double* const d = dst + (PVX + m) * sv;
      const double* const q = src + (PVX + m) * sv;
      const double f = signs[m];
      GRANHYDRO_IVDEP
      for (int i = 0; i < NX; ++i) d[i] = f * q[image(i, 0)];
    }
    if (!r.has(PP)) return;
    GRANHYDRO_IVDEP
    for (int i = 0; i < NX; ++i) {
      const int is = image(i, 0);
      dst[PP * sv + i] = rule.pressure(src[PP * sv + is], src[PN * sv + is], layer, top);
    }
  }
};

}  // namespace box_ghost_kernels

void fill_box_ghosts(const Array4& W, const Grid& gr, bool periodic_z, const WallConfig& walls, double g_eff,
                     PrimRange r) {
  const box_ghost_kernels::BoxGhosts ghosts{
      W, {gr.nx, gr.ny, gr.nz}, {gr.gx, gr.gy, gr.gz}, !periodic_z, WallMirror::of(walls, gr, g_eff), r};
  for_each_row("box_ghosts", Box{0, 0, 0, gr.NX(), gr.NY(), gr.NZ()}, ghosts);
}

}  // namespace granhydro
