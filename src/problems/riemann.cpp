// The Riemann problem: problem.left in the cells whose centre lies below problem.position along
// problem.direction, problem.right in the others (brief §9.5). x and y are periodic, and so is z
// with grid.periodic_z: the box's edge is then a second interface, the first one mirrored, whose
// waves meet the first one's after about L/2 over the fastest wave speed. Along z with walls the
// walls reflect instead.
#include "granhydro/physics/granular.hpp"
#include "granhydro/problems/cell_state.hpp"

namespace granhydro {

void set_riemann(const SimConfig& cfg, const Grid& gr, HostView U) {
  const Granular g = cfg.granular;
  const ProblemConfig& p = cfg.problem;
  const int dir = axis_index(p.direction);
  const FlowState* sides[2] = {&p.left, &p.right};
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const FlowState& s = *sides[cell_centre(gr, dir, i, j, k) < p.position ? 0 : 1];
        const double u[3] = {s.ux, s.uy, s.uz};
        store_primitive(U, gr, i, j, k, g.number_density(s.nu), u, s.T);
      }
}

}  // namespace granhydro
