// A shear wave on problem.state (brief §9.2, §9.4): the velocity along the next axis (x -> uy,
// y -> uz, z -> ux) gets amplitude * c * sin(k x), x along problem.direction, k = 2 pi modes / L,
// c the state's sound speed. n, T and p stay uniform: linearised, the transverse momentum
// decouples, so the wave does not travel; viscosity damps it at mu k^2 / n (elastic), or as
// (1 + t/t0)^(-k^2 nu_k0 t0) in a cooling gas.
#include <cmath>

#include "granhydro/physics/granular.hpp"
#include "granhydro/problems/cell_state.hpp"

namespace granhydro {

void set_shear_wave(const SimConfig& cfg, const Grid& gr, HostView U) {
  const Granular g = cfg.granular;
  const ProblemConfig& p = cfg.problem;
  const FlowState& s = p.state;
  const int dir = axis_index(p.direction), across = (dir + 1) % 3;
  const double n0 = g.number_density(s.nu), c = g.sound_speed(n0, s.T);
  const double k = 2.0 * kPi * p.modes / box_length(gr, dir);
  for (int kk = 0; kk < gr.nz; ++kk)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        double u[3] = {s.ux, s.uy, s.uz};
        u[across] += p.amplitude * c * std::sin(k * cell_centre(gr, dir, i, j, kk));
        store_primitive(U, gr, i, j, kk, n0, u, s.T);
      }
}

}  // namespace granhydro
