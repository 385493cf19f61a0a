#pragma once
// Limited slopes for the MUSCL reconstruction. Face values are the cell value -/+ half the slope;
// both limiters keep face values within the neighbouring cell values (positivity of n, p, T).
#include "granhydro/compat.hpp"
#include "granhydro/driver/sim_config.hpp"

namespace granhydro {

// Limited cell slope (a difference, not a derivative) from the backward and forward differences.
KOKKOS_INLINE_FUNCTION double limited_slope(double dm, double dp, Limiter lim) {
  if (dm * dp <= 0.0) return 0.0;
  const double s = dm > 0.0 ? 1.0 : -1.0;
  const double am = dabs(dm), ap = dabs(dp);
  if (lim == Limiter::minmod) return s * dmin(am, ap);
  return s * dmin(dmin(2.0 * am, 2.0 * ap), 0.5 * (am + ap));  // monotonized central
}

}  // namespace granhydro
