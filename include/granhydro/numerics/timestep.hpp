#pragma once
// The explicit stability limits of physics-brief §2, reduced over all cells in one parallel_reduce.
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

struct StepLimits {
  double acoustic = 1e300;  // 1 / sum_d (|u_d| + c)/dx_d
  double viscous = 1e300;   // 1 / (2 D_v sum_d 1/dx_d^2), D_v = (4mu/3 + lambda)/n (split: faces)
  double thermal = 1e300;   // same with D_T = 2 kappa/(3 n)
  double cooling = 1e300;   // (3/2) n T / gamma
  // 1 / sum_d max_cells (|u_d| + c)/dx_d: the first-order fallback is positivity-preserving for
  // dt up to this (numerics/positivity). It binds only in 2D/3D when cfl > 1/dims.
  double positivity = 1e300;
  // Its parts, max over the cells of (|u_d| + c)/dx_d per direction: a decomposed run takes the
  // maximum of each over the ranks and the limit from those (a minimum of the ranks' limits would
  // not be the serial one: the three maxima can lie on different ranks).
  double rate[3] = {0, 0, 0};
};

// transport/loss off: those limits stay at 1e300. split (RKL2): viscous and thermal are the
// forward-Euler limits of the discrete operators with their face coefficients (the bound the
// super-time-step's stage count is taken from, see numerics/super_time_step.hpp), and cooling is
// not a limit (it is integrated exactly) and stays at 1e300.
StepLimits step_limits(const Fields& f, bool transport, bool loss, bool split = false);

}  // namespace granhydro
