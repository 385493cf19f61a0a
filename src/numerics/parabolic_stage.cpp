// The fused RKL2 stage (numerics/super_time_step.hpp, parabolic_stage): each cell computes the
// viscous fluxes of its own faces (viscous_face.hpp) and takes its stage (rkl2_cell.hpp) in one
// pass, so the fluxes never go through memory. The split pair (viscous_flux, then rkl2_stage) wrote
// 5 doubles a face and read them back, 3s passes a step; here a stage reads U, Y_0, Y_{j-2}, M0 and
// W(Y_{j-1}), and writes Y_j and W(Y_j) (into Fields::W_next: its neighbours still read W(Y_{j-1});
// n and dufour, which the stages keep, are put there once a half step: rkl2_begin_primitives).
// A face shared by two cells is computed by both, with the same arithmetic, so each gets the same
// bits the face kernel would have stored. A host thread takes a block of rows (up to 8 along k by
// 32 along j: mesh/loops.hpp, RowBlocks) and walks each j up k, so it computes the x faces of a
// chunk of cells once (one face more than its cells), the z faces once (one row more than a j's
// rows) and the y faces once (one row more than the block's j rows).
// The wall faces are the exception: their rules (the clip against the inviscid wall flux, the
// inelastic sink) are applied by the face kernel on the two wall rows, into F[2], and read here.
#include <utility>

#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "rkl2_cell.hpp"
#include "viscous_face.hpp"

namespace granhydro {
// A named namespace, not the anonymous one: a CUDA build never calls row(), and nvcc warns about an
// unreferenced member of a class with internal linkage.
namespace parabolic_kernels {

template <bool First, int Active, bool DensityHeat>
struct ParabolicStage {
  static constexpr bool X = (Active & 1) != 0, Y = (Active & 2) != 0, Z = (Active & 4) != 0;
  Rkl2Cell<First> cell;
  ViscousFace<0, DensityHeat, Active> fx;
  ViscousFace<1, DensityHeat, Active> fy;
  ViscousFace<2, DensityHeat, Active> fz;
  const double* Fz;  // F[2], where the face kernel left the wall faces' fluxes
  Strides st;
  double inv_dx, inv_dy, inv_dz;  // 1/spacing (of the active directions)

  // The flux of a face that is not a wall's: what viscous_flux stores there (a parabolic sub-step's
  // flux starts from zero).
  template <class Face>
  KOKKOS_FORCEINLINE_FUNCTION static void face_flux(const Face& face, int k, long o, double (&f)[kNCons]) {
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) f[v] = 0.0;
    face.template add<false>(k, o, 0.0, f);
  }
  // The z face below the cell at offset o of row k: a wall's from F[2].
  KOKKOS_FORCEINLINE_FUNCTION void z_face(int k, long o, double (&f)[kNCons]) const {
    if (fz.walls.at(k)) {
      GRANHYDRO_UNROLL
      for (int v = 0; v < kNCons; ++v) f[v] = Fz[v * st.sv + o];
    } else {
      face_flux(fz, k, o, f);
    }
  }
  // -div F of one variable from its face fluxes (below, above): as the split stage forms it.
  KOKKOS_FORCEINLINE_FUNCTION double rate(double xl, double xh, double yl, double yh, double zl, double zh) const {
    double d = 0.0;
    if constexpr (X) d += (xh - xl) * inv_dx;
    if constexpr (Y) d += (yh - yl) * inv_dy;
    if constexpr (Z) d += (zh - zl) * inv_dz;
    return -d;
  }

  // Device backends: one cell per thread, every face of it.
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& flagged, double& T_cells, double& energy) const {
    const long o = st.cell(k, j, i);
    double xl[kNCons] = {}, xh[kNCons] = {}, yl[kNCons] = {}, yh[kNCons] = {}, zl[kNCons] = {}, zh[kNCons] = {};
    if constexpr (X) {
      face_flux(fx, k, o, xl);
      face_flux(fx, k, o + 1, xh);
    }
    if constexpr (Y) {
      face_flux(fy, k, o, yl);
      face_flux(fy, k, o + st.sj, yh);
    }
    if constexpr (Z) {
      z_face(k, o, zl);
      z_face(k + 1, o + st.sk, zh);
    }
    double m[kNCons] = {0.0};
    GRANHYDRO_UNROLL
    for (int v = IMX; v <= IEN; ++v) m[v] = rate(xl[v], xh[v], yl[v], yh[v], zl[v], zh[v]);
    double a, b, c;
    cell.update(o, m, a, b, c);
    flagged += a;
    T_cells += b;
    energy += c;
  }

  // Host backends: a block of rows, k0 .. k1 - 1 by j0 .. j1 - 1, a chunk of cells at a time, each
  // j walked up k, so that every face between two rows of the block is computed once: each row's
  // faces into local arrays (vectorised loops), the z faces above a row become the ones below the
  // next up k, the y faces above it the ones below the row of the next j; then its cells (a
  // vectorised loop). Each row's sums are formed in its cells' order and added in the rows' order
  // (j, then k), as the split stage's for one j. The chunk: a whole row of BD11's boxes where the
  // buffers allow (84 cells in 3D, 336 in the slice); 64 cells measured slower in both.
  KOKKOS_INLINE_FUNCTION void rows(int k0, int k1, int j0, int j1, int i0, int i1, double& flagged, double& T_cells,
                                   double& energy) const {
    const ParabolicStage self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long sj = st.sj, sk = st.sk, sv = st.sv;
    constexpr int kChunk = Y ? 128 : 512, kV = kNCons - 1;  // momentum and energy: there is no mass flux
    constexpr int kK = loops_detail::kRowBlock, kJ = loops_detail::kRowBlockJ;
    double sums[kJ][kK][3] = {};
    for (int c0 = i0; c0 < i1; c0 += kChunk) {
      const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
      // the faces of the active directions only (an inactive one's array is never read); with the
      // sums, ≈ 87 KB of stack with y active (68 KB without): well within an OpenMP worker's
      // (2 MiB or more by default in libgomp and libomp)
      double x[kV][X ? kChunk + 1 : 1];
      double y[2][kK][kV][Y ? kChunk : 1];  // each row's y faces below and above, by turns along j
      double z[2][kV][Z ? kChunk : 1];      // the z faces below and above the row, by turns along k
      // The z faces of row kf (below the cells at o0 + i) into z[side]: a wall's from F[2].
      auto z_faces = [&](int kf, long o0, int side) {
        if (self.fz.walls.at(kf)) {
          for (int v = 0; v < kV; ++v)
            for (int i = c0; i < c1; ++i) z[side][v][i - c0] = self.Fz[(v + 1) * sv + o0 + i];
        } else {
          GRANHYDRO_IVDEP
          for (int i = c0; i < c1; ++i) {
            double f[kNCons];
            face_flux(self.fz, kf, o0 + i, f);
            for (int v = 0; v < kV; ++v) z[side][v][i - c0] = f[v + 1];
          }
        }
      };
      // The y faces below the cells at o0 + i (row k) into y[side][k - k0].
      auto y_faces = [&](int k, long o0, int side) {
        GRANHYDRO_IVDEP
        for (int i = c0; i < c1; ++i) {
          double f[kNCons];
          face_flux(self.fy, k, o0 + i, f);
          for (int v = 0; v < kV; ++v) y[side][k - k0][v][i - c0] = f[v + 1];
        }
      };
      int lo = 0;
      for (int j = j0; j < j1; ++j) {
        const int hi = 1 - lo;
        int below = 0;
        if constexpr (Z) z_faces(k0, self.st.cell(k0, j, 0), below);
        for (int k = k0; k < k1; ++k) {
          const long o0 = self.st.cell(k, j, 0);
          const int above = 1 - below;
          if constexpr (Z) z_faces(k + 1, o0 + sk, above);
          if constexpr (X) {
            GRANHYDRO_IVDEP
            for (int i = c0; i <= c1; ++i) {
              double f[kNCons];
              face_flux(self.fx, k, o0 + i, f);
              for (int v = 0; v < kV; ++v) x[v][i - c0] = f[v + 1];
            }
          }
          if constexpr (Y) {
            if (j == j0) y_faces(k, o0, lo);
            y_faces(k, o0 + sj, hi);
          }
          double a[kChunk], b[kChunk], c[kChunk];
          GRANHYDRO_IVDEP
          for (int i = c0; i < c1; ++i) {
            const int n = i - c0;
            double m[kNCons] = {0.0};
            for (int v = 0; v < kV; ++v) {  // -div F, formed as rate() forms it
              double d = 0.0;
              if constexpr (X) d += (x[v][n + 1] - x[v][n]) * self.inv_dx;
              if constexpr (Y) d += (y[hi][k - k0][v][n] - y[lo][k - k0][v][n]) * self.inv_dy;
              if constexpr (Z) d += (z[above][v][n] - z[below][v][n]) * self.inv_dz;
              m[v + 1] = -d;
            }
            self.cell.update(o0 + i, m, a[n], b[n], c[n]);
          }
          double(&row)[3] = sums[j - j0][k - k0];
          for (int n = 0; n < c1 - c0; ++n) {
            row[0] += a[n];
            row[1] += b[n];
            row[2] += c[n];
          }
          below = above;
        }
        lo = hi;
      }
    }
    for (int j = 0; j < j1 - j0; ++j)
      for (int r = 0; r < k1 - k0; ++r) {
        flagged += sums[j][r][0];
        T_cells += sums[j][r][1];
        energy += sums[j][r][2];
      }
  }
};

// Cells: one cell per index on every backend (the device path, which a host backend never takes
// otherwise); else the backend's own pattern.
template <bool First, int Active, bool DensityHeat>
void launch(const Fields& f, const FluxParams& p, int j, const Rkl2Coefficients& c, double tau, double T_floor,
            const Box& cells, const DeviceSums<>& report, bool cell_by_cell) {
  const Grid& gr = f.grid;
  const ParabolicStage<First, Active, DensityHeat> stage{rkl2_cell<First>(f, j, c, tau, T_floor, f.W_next),
                                                         viscous_face<0, DensityHeat, Active>(f.W, gr, p),
                                                         viscous_face<1, DensityHeat, Active>(f.W, gr, p),
                                                         viscous_face<2, DensityHeat, Active>(f.W, gr, p),
                                                         gr.active(2) ? f.F[2].data() : nullptr,
                                                         Strides::of(f.U),
                                                         gr.active(0) ? 1.0 / gr.dx : 0.0,
                                                         gr.active(1) ? 1.0 / gr.dy : 0.0,
                                                         gr.active(2) ? 1.0 / gr.dz : 0.0};
  if (cell_by_cell)
    reduce_each_flat_cell_into<kRkl2StageSums>("rkl2_stage_cells", cells, stage, report);
  else
    reduce_each_row_block_into<kRkl2StageSums>("rkl2_stage", cells, stage, report);
}

template <bool DensityHeat>
void launch(const Fields& f, const FluxParams& p, int s, int j, double tau, double T_floor, const Box& cells,
            const DeviceSums<>& report, bool cell_by_cell) {
  const Rkl2Coefficients c = rkl2_coefficients(s, j);
  with_active_mask(f.grid, [&](auto mask) {
    constexpr int active = decltype(mask)::value;
    if (j == 1)
      launch<true, active, DensityHeat>(f, p, j, c, tau, T_floor, cells, report, cell_by_cell);
    else
      launch<false, active, DensityHeat>(f, p, j, c, tau, T_floor, cells, report, cell_by_cell);
  });
}

}  // namespace parabolic_kernels

void parabolic_stage(const Fields& f, const FluxParams& p, int s, int j, double tau, double T_floor, const Box& cells,
                     const DeviceSums<>& report, bool cell_by_cell) {
  if (p.granular.has_density_heat_flux())
    parabolic_kernels::launch<true>(f, p, s, j, tau, T_floor, cells, report, cell_by_cell);
  else
    parabolic_kernels::launch<false>(f, p, s, j, tau, T_floor, cells, report, cell_by_cell);
}

void rkl2_rotate_primitives(Fields& f) { std::swap(f.W, f.W_next); }

void rkl2_begin_primitives(const Fields& f) {
  // On the solver's execution space: queued with the stages after it, no fence of its own
  const auto all = Kokkos::ALL;
  for (const int v : {int(PN), int(PDUF)})
    Kokkos::deep_copy(ExecSpace(), Kokkos::subview(f.W_next, v, all, all, all), Kokkos::subview(f.W, v, all, all, all));
}

bool uses_fused_stage(const NumericsConfig& n) {
  if (!uses_super_time_stepping(n)) return false;
  return n.rkl2_kernel != Rkl2Kernel::split;  // automatic: fused on every backend
}

}  // namespace granhydro
