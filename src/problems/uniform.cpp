// A uniform state, problem.state, everywhere: the base of the homogeneous tests (Haff's cooling,
// brief §9.1; a Galilean-boosted gas). n carries the shaken layer's seeded perturbation when
// init.perturbation > 0 (the same noise, cell for cell), the velocity and T do not.
#include "granhydro/physics/granular.hpp"
#include "granhydro/problems/cell_state.hpp"
#include "granhydro/problems/seeded_noise.hpp"

namespace granhydro {

void set_uniform(const SimConfig& cfg, const Grid& gr, HostView U) {
  const Granular g = cfg.granular;
  const FlowState& s = cfg.problem.state;
  const InitConfig& in = cfg.init;
  const double n0 = g.number_density(s.nu);
  const double u[3] = {s.ux, s.uy, s.uz};
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const double n = in.perturbation > 0 ? perturbed(n0, in.perturbation, in.seed, cell_id(gr, i, j, k)) : n0;
        store_primitive(U, gr, i, j, k, n, u, s.T);
      }
}

}  // namespace granhydro
