#include "granhydro/numerics/timestep.hpp"

#include "granhydro/mesh/loops.hpp"
#include "granhydro/mesh/row_pointers.hpp"

namespace granhydro {
namespace {

// No limit from this cell: Min's identity, the value a reduction that nothing entered returns.
constexpr double kHuge = Kokkos::reduction_identity<double>::min();

// On the raw offsets of mesh/row_pointers.hpp, so that a host row vectorises (a View read per
// cell kept the loop scalar, its divisions one at a time).
struct Limits {
  const double* W;
  Strides st;
  double idx, idy, idz, sum_idx2;
  bool transport, loss, faces;

  // sum over the active directions (Mask, mesh/row_pointers.hpp) of (c(-1/2) + c(+1/2)) / dx_d^2,
  // with c at a face the mean of its two cells (what the flux kernels use): twice the diagonal of
  // the discrete diffusion operator, by Gershgorin also a bound on its spectral radius up to a
  // factor 2.
  template <int Mask>
  KOKKOS_FORCEINLINE_FUNCTION double face_sum(int v, long o) const {
    const double* w = W + v * st.sv;
    const double c = w[o];
    double s = 0.0;
    if constexpr ((Mask & 1) != 0) s += (c + 0.5 * (w[o - 1] + w[o + 1])) * idx * idx;
    if constexpr ((Mask & 2) != 0) s += (c + 0.5 * (w[o - st.sj] + w[o + st.sj])) * idy * idy;
    if constexpr ((Mask & 4) != 0) s += (c + 0.5 * (w[o - st.sk] + w[o + st.sk])) * idz * idz;
    return s;
  }

  // The limits of the cell at offset o, each as the value it offers its reduction, but for the
  // split step's transport limits (cell_of_faces): the explicit step's transport limits from the
  // cell's own coefficients, the cooling limit, the acoustic one.
  KOKKOS_FORCEINLINE_FUNCTION void cell(long o, double* v) const {
    const long sv = st.sv;
    const double n = W[PN * sv + o], c = W[PC * sv + o], T = W[PT * sv + o];
    const double ax = (dabs(W[PVX * sv + o]) + c) * idx, ay = (dabs(W[PVY * sv + o]) + c) * idy,
                 az = (dabs(W[PVZ * sv + o]) + c) * idz;
    double vis = kHuge, th = kHuge, co = kHuge;
    if (transport) {
      const double Dv = ((4.0 / 3.0) * W[PMU * sv + o] + W[PLAM * sv + o]) / n;
      const double Dt = 2.0 * W[PKAP * sv + o] / (3.0 * n);
      vis = 1.0 / (2.0 * Dv * sum_idx2);
      th = 1.0 / (2.0 * Dt * sum_idx2);
    }
    if (loss && !faces) {
      const double gam = W[PGAM * sv + o];
      if (gam > 0.0) co = 1.5 * n * T / gam;
    }
    v[0] = 1.0 / (ax + ay + az);
    v[1] = vis;
    v[2] = th;
    v[3] = co;
    v[4] = ax;
    v[5] = ay;
    v[6] = az;
  }

  KOKKOS_FORCEINLINE_FUNCTION static void fold(double& ac, double& vis, double& th, double& co, double& rx, double& ry,
                                               double& rz, const double v[7]) {
    ac = dmin(ac, v[0]);
    vis = dmin(vis, v[1]);
    th = dmin(th, v[2]);
    co = dmin(co, v[3]);
    rx = dmax(rx, v[4]);
    ry = dmax(ry, v[5]);
    rz = dmax(rz, v[6]);
  }

  // Device backends: one cell, folded into the reductions' values.
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& ac, double& vis, double& th,
                                         double& co, double& rx, double& ry, double& rz) const {
    double v[7];
    cell(st.cell(k, j, i), v);
    fold(ac, vis, th, co, rx, ry, rz, v);
  }

  // The limits of the split step with transport: the transport limits from the faces (forward
  // Euler is stable for dt <= 1 / diagonal: 1/(2 D sum 1/dx^2) on a uniform state), no cooling
  // limit, the active directions known at compile time: no branch, so a host row vectorises.
  template <int Mask>
  KOKKOS_FORCEINLINE_FUNCTION void cell_of_faces(long o, double* v) const {
    const long sv = st.sv;
    const double n = W[PN * sv + o], c = W[PC * sv + o];
    const double ax = (dabs(W[PVX * sv + o]) + c) * idx, ay = (dabs(W[PVY * sv + o]) + c) * idy,
                 az = (dabs(W[PVZ * sv + o]) + c) * idz;
    const double dv = (4.0 / 3.0) * face_sum<Mask>(PMU, o) + face_sum<Mask>(PLAM, o);
    v[0] = 1.0 / (ax + ay + az);
    v[1] = n / dv;
    v[2] = 1.5 * n / face_sum<Mask>(PKAP, o);
    v[3] = kHuge;
    v[4] = ax;
    v[5] = ay;
    v[6] = az;
  }
};

// The split step's limits (Limits::cell_of_faces), on host backends in vectorised chunks of a
// row, each cell's then folded in the cells' order, so the result is the cell-by-cell one, NaNs
// included (a minimum's NaN depends on the order). Mask: the active directions.
template <int Mask>
struct LimitRows {
  Limits l;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& ac, double& vis, double& th,
                                         double& co, double& rx, double& ry, double& rz) const {
    double v[7];
    l.template cell_of_faces<Mask>(l.st.cell(k, j, i), v);
    Limits::fold(ac, vis, th, co, rx, ry, rz, v);
  }
  KOKKOS_INLINE_FUNCTION void row(int k, int j, int i0, int i1, double& ac, double& vis, double& th, double& co,
                                  double& rx, double& ry, double& rz) const {
    const Limits self = l;  // a local copy: its members stay in registers
    const long o0 = self.st.cell(k, j, 0);
    constexpr int kChunk = 64;
    for (int c0 = i0; c0 < i1; c0 += kChunk) {
      const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
      double v[7][kChunk];
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) {
        double c[7];
        self.template cell_of_faces<Mask>(o0 + i, c);
        for (int q = 0; q < 7; ++q) v[q][i - c0] = c[q];
      }
      for (int i = 0; i < c1 - c0; ++i) {
        const double c[7] = {v[0][i], v[1][i], v[2][i], v[3][i], v[4][i], v[5][i], v[6][i]};
        Limits::fold(ac, vis, th, co, rx, ry, rz, c);
      }
    }
  }
};

}  // namespace

StepLimits step_limits(const Fields& f, bool transport, bool loss, bool split) {
  const Grid& gr = f.grid;
  const double ix = gr.active(0) ? 1.0 / gr.dx : 0.0, iy = gr.active(1) ? 1.0 / gr.dy : 0.0,
               iz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  const Limits limits{f.W.data(), Strides::of(f.W), ix, iy, iz, ix * ix + iy * iy + iz * iz, transport, loss, split};
  StepLimits s;
  double rx = 0, ry = 0, rz = 0;
  auto reduce = [&](auto kernel, auto launch) {
    launch("step_limits", gr.interior(), kernel, Kokkos::Min<double>(s.acoustic), Kokkos::Min<double>(s.viscous),
           Kokkos::Min<double>(s.thermal), Kokkos::Min<double>(s.cooling), Kokkos::Max<double>(rx),
           Kokkos::Max<double>(ry), Kokkos::Max<double>(rz));
  };
  if (transport && split) {  // the split step's, twice a step: by rows
    with_active_mask(gr, [&](auto mask) {
      reduce(LimitRows<decltype(mask)::value>{limits}, [](auto&&... a) { reduce_each_row(a...); });
    });
  } else {
    reduce(limits, [](auto&&... a) { reduce_each_cell(a...); });
  }
  s.rate[0] = rx;
  s.rate[1] = ry;
  s.rate[2] = rz;
  s.positivity = 1.0 / (rx + ry + rz);
  return s;
}

}  // namespace granhydro
