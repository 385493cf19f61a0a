#include "granhydro/numerics/timestep.hpp"

#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

// No limit from this cell: Min's identity, the value a reduction that nothing entered returns.
constexpr double kHuge = Kokkos::reduction_identity<double>::min();

struct Limits {
  Array4 W;
  double idx, idy, idz, sum_idx2;
  bool transport, loss, faces;

  // sum over the active directions of (c(-1/2) + c(+1/2)) / dx_d^2, with c at a face the mean of
  // its two cells (what the flux kernels use): twice the diagonal of the discrete diffusion
  // operator, by Gershgorin also a bound on its spectral radius up to a factor 2.
  KOKKOS_INLINE_FUNCTION double face_sum(int v, int k, int j, int i) const {
    const double c = W(v, k, j, i);
    double s = 0.0;
    if (idx != 0.0) s += (c + 0.5 * (W(v, k, j, i - 1) + W(v, k, j, i + 1))) * idx * idx;
    if (idy != 0.0) s += (c + 0.5 * (W(v, k, j - 1, i) + W(v, k, j + 1, i))) * idy * idy;
    if (idz != 0.0) s += (c + 0.5 * (W(v, k - 1, j, i) + W(v, k + 1, j, i))) * idz * idz;
    return s;
  }

  // The limits of the cell (k, j, i), each as the value it offers its reduction.
  KOKKOS_FORCEINLINE_FUNCTION void cell(int k, int j, int i, double& ac, double& vis, double& th, double& co,
                                        double& rx, double& ry, double& rz) const {
    const double n = W(PN, k, j, i), c = W(PC, k, j, i), T = W(PT, k, j, i);
    const double ax = (dabs(W(PVX, k, j, i)) + c) * idx, ay = (dabs(W(PVY, k, j, i)) + c) * idy,
                 az = (dabs(W(PVZ, k, j, i)) + c) * idz;
    ac = 1.0 / (ax + ay + az);
    rx = ax;
    ry = ay;
    rz = az;
    vis = kHuge;
    th = kHuge;
    co = kHuge;
    if (transport && faces) {
      // Forward Euler is stable for dt <= 1 / diagonal: 1/(2 D sum 1/dx^2) on a uniform state.
      const double dv = (4.0 / 3.0) * face_sum(PMU, k, j, i) + face_sum(PLAM, k, j, i);
      vis = n / dv;
      th = 1.5 * n / face_sum(PKAP, k, j, i);
    } else if (transport) {
      const double Dv = ((4.0 / 3.0) * W(PMU, k, j, i) + W(PLAM, k, j, i)) / n;
      const double Dt = 2.0 * W(PKAP, k, j, i) / (3.0 * n);
      vis = 1.0 / (2.0 * Dv * sum_idx2);
      th = 1.0 / (2.0 * Dt * sum_idx2);
    }
    if (loss && !faces) {
      const double gam = W(PGAM, k, j, i);
      if (gam > 0.0) co = 1.5 * n * T / gam;
    }
  }

  KOKKOS_INLINE_FUNCTION void fold(double& ac, double& vis, double& th, double& co, double& rx, double& ry, double& rz,
                                   const double v[7]) const {
    ac = dmin(ac, v[0]);
    vis = dmin(vis, v[1]);
    th = dmin(th, v[2]);
    co = dmin(co, v[3]);
    rx = dmax(rx, v[4]);
    ry = dmax(ry, v[5]);
    rz = dmax(rz, v[6]);
  }

  // One cell, folded into the reductions' values (mesh/loops.hpp: reduce_each_cell walks the cells
  // in order, so the result is the cell-by-cell one, NaNs included).
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& ac, double& vis, double& th,
                                         double& co, double& rx, double& ry, double& rz) const {
    double v[7];
    cell(k, j, i, v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    fold(ac, vis, th, co, rx, ry, rz, v);
  }
};

}  // namespace

StepLimits step_limits(const Fields& f, bool transport, bool loss, bool split) {
  const Grid& gr = f.grid;
  const double ix = gr.active(0) ? 1.0 / gr.dx : 0.0, iy = gr.active(1) ? 1.0 / gr.dy : 0.0,
               iz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  const Limits limits{f.W, ix, iy, iz, ix * ix + iy * iy + iz * iz, transport, loss, split};
  StepLimits s;
  double rx = 0, ry = 0, rz = 0;
  reduce_each_cell("step_limits", gr.interior(), limits, Kokkos::Min<double>(s.acoustic),
                   Kokkos::Min<double>(s.viscous), Kokkos::Min<double>(s.thermal), Kokkos::Min<double>(s.cooling),
                   Kokkos::Max<double>(rx), Kokkos::Max<double>(ry), Kokkos::Max<double>(rz));
  s.rate[0] = rx;
  s.rate[1] = ry;
  s.rate[2] = rz;
  s.positivity = 1.0 / (rx + ry + rz);
  return s;
}

}  // namespace granhydro
