#include "granhydro/boundary/box_ghosts.hpp"

#include "granhydro/boundary/wall_mirror.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

struct BoxGhosts {
  Array4 W;
  int n[3], g[3];  // interior cells and ghost widths, x, y, z
  bool walls;      // z: mirrored at the plate and the ceiling (else periodic)
  WallMirror rule;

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
      rule.fill(W, k, j, i, km, js, is, layer, top);
      return;
    }
    const int ks = image(k, 2);
    if (ks == k && js == j && is == i) return;
    for (int v = 0; v < kNPrim; ++v) W(v, k, j, i) = W(v, ks, js, is);
  }

  // Host backends: a (k, j) row; an interior row has only its x ghosts to fill.
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1) const {
    const bool interior_row = image(j, 1) == j && k >= g[2] && k < g[2] + n[2];
    if (interior_row) {
      for (int v = 0; v < kNPrim; ++v)
        for (int c = 0; c < g[0]; ++c) {
          W(v, k, j, c) = W(v, k, j, c + n[0]);
          W(v, k, j, g[0] + n[0] + c) = W(v, k, j, g[0] + c);
        }
      return;
    }
    for (int i = i0; i < i1; ++i) (*this)(k, j, i);
  }
};

}  // namespace

void fill_box_ghosts(const Array4& W, const Grid& gr, bool periodic_z, const WallConfig& walls, double g_eff) {
  const BoxGhosts k{W, {gr.nx, gr.ny, gr.nz}, {gr.gx, gr.gy, gr.gz}, !periodic_z, WallMirror::of(walls, gr, g_eff)};
  for_each_row("box_ghosts", Box{0, 0, 0, gr.NX(), gr.NY(), gr.NZ()}, k);
}

}  // namespace granhydro
