// A travelling sound wave on problem.state: the right-going acoustic eigenmode of the inviscid,
// elastic equations linearised about (n0, u0, T0) (brief §8, §9.4). With s = sin(k x), x along
// problem.direction and k = 2 pi modes / L:
//   n = n0 (1 + eps s),  u_d = u0_d + c eps s,  T = T0 (1 + (2/3) chi eps s),
// continuity gives du = c dn/n for a wave moving at c relative to the gas, and the adiabat
// (dT/dn)_s = (2/3) T chi / n gives dT. c is the adiabatic sound speed of the Goldshtein EOS,
// c^2 = T chi [1 + (2/3) chi + (nu/chi) dchi/dnu]; a wave with dT = 0 (isothermal) would instead
// split into a right and a left wave and a standing entropy mode. problem.amplitude is the
// pressure's, dp/p = (n0 c^2 / p0) eps: then dn/n and dT/T are both below it, so the state stays
// positive for any amplitude < 1.
#include <cmath>

#include "granhydro/physics/granular.hpp"
#include "granhydro/problems/cell_state.hpp"

namespace granhydro {

void set_sound_wave(const SimConfig& cfg, const Grid& gr, HostView U) {
  const Granular g = cfg.granular;
  const ProblemConfig& p = cfg.problem;
  const FlowState& s = p.state;
  const int dir = axis_index(p.direction);
  const double n0 = g.number_density(s.nu), chi = g.chi(s.nu), c = g.sound_speed(n0, s.T);
  const double eps = p.amplitude * s.T * chi / (c * c);  // dn/n from dp/p: p = n T chi, dp = c^2 dn
  const double k = 2.0 * kPi * p.modes / box_length(gr, dir);
  for (int kk = 0; kk < gr.nz; ++kk)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const double wave = eps * std::sin(k * cell_centre(gr, dir, i, j, kk));
        double u[3] = {s.ux, s.uy, s.uz};
        u[dir] += c * wave;
        store_primitive(U, gr, i, j, kk, n0 * (1.0 + wave), u, s.T * (1.0 + (2.0 / 3.0) * chi * wave));
      }
}

}  // namespace granhydro
