#include "granhydro/numerics/timestep.hpp"

namespace granhydro {
namespace {

struct Limits {
  Array4 W;
  Box box;
  double idx, idy, idz, sum_idx2;
  bool transport, loss;
  Granular g;

  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& ac, double& vis, double& th, double& co,
                                         double& rx, double& ry, double& rz) const {
    int k, j, i;
    box.index(id, k, j, i);
    const double n = W(PN, k, j, i), c = W(PC, k, j, i), T = W(PT, k, j, i);
    const double ax = (dabs(W(PVX, k, j, i)) + c) * idx, ay = (dabs(W(PVY, k, j, i)) + c) * idy,
                 az = (dabs(W(PVZ, k, j, i)) + c) * idz;
    ac = dmin(ac, 1.0 / (ax + ay + az));
    rx = dmax(rx, ax);
    ry = dmax(ry, ay);
    rz = dmax(rz, az);
    if (transport) {
      const double Dv = ((4.0 / 3.0) * W(PMU, k, j, i) + W(PLAM, k, j, i)) / n;
      const double Dt = 2.0 * W(PKAP, k, j, i) / (3.0 * n);
      vis = dmin(vis, 1.0 / (2.0 * Dv * sum_idx2));
      th = dmin(th, 1.0 / (2.0 * Dt * sum_idx2));
    }
    if (loss) {
      const double gam = W(PGAM, k, j, i);
      if (gam > 0.0) co = dmin(co, 1.5 * n * T / gam);
    }
  }
};

}  // namespace

double StepLimits::dt(double cfl, double cfl_diffusive, double positivity_cfl) const {
  const double diff = dmin(dmin(viscous, thermal), cooling);
  return dmin(dmin(cfl * acoustic, cfl_diffusive * diff), positivity_cfl * positivity);
}

StepLimits step_limits(const Fields& f, const Granular& g, bool transport, bool loss) {
  const Grid& gr = f.grid;
  const double ix = gr.active(0) ? 1.0 / gr.dx : 0.0, iy = gr.active(1) ? 1.0 / gr.dy : 0.0,
               iz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  Limits k{f.W, gr.interior(), ix, iy, iz, ix * ix + iy * iy + iz * iz, transport, loss, g};
  StepLimits s;
  double rx = 0, ry = 0, rz = 0;
  Kokkos::parallel_reduce("step_limits", Policy(0, k.box.size()), k,
                          Kokkos::Min<double>(s.acoustic), Kokkos::Min<double>(s.viscous),
                          Kokkos::Min<double>(s.thermal), Kokkos::Min<double>(s.cooling),
                          Kokkos::Max<double>(rx), Kokkos::Max<double>(ry), Kokkos::Max<double>(rz));
  s.positivity = 1.0 / (rx + ry + rz);
  return s;
}

}  // namespace granhydro
