#pragma once
// Limited slopes for the MUSCL reconstruction. Face values are the cell value -/+ half the slope;
// both limiters keep face values within the neighbouring cell values (positivity of n, p, T).
#include "granhydro/compat.hpp"
#include "granhydro/config/run_config.hpp"

namespace granhydro {

// Limited cell slope (a difference, not a derivative) from the backward and forward differences.
// Written without data-dependent branches (selects compile to masks/cmov): the signs of the
// differences are unpredictable in a shock or a noisy layer, and mispredictions dominated the
// flux kernel's cost on CPUs.
KOKKOS_FORCEINLINE_FUNCTION double limited_slope(double dm, double dp, Limiter lim) {
  const double am = dabs(dm), ap = dabs(dp);
  const double same = dm * dp > 0.0 ? 1.0 : 0.0;  // 0 at an extremum
  const double s = dm > 0.0 ? same : -same;
  const double mag =
      lim == Limiter::minmod ? dmin(am, ap) : dmin(dmin(2.0 * am, 2.0 * ap), 0.5 * (am + ap));  // monotonized central
  return s * mag;
}

}  // namespace granhydro
