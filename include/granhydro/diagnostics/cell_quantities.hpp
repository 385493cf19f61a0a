#pragma once
// Per-cell derived quantities of the primitive state, written once for the on-device reductions
// (diagnostics/totals) and the host-side snapshot fields alike. W is any 4D view (device array or
// its host mirror) indexed (variable, k, j, i) with the ghosts filled.
#include "granhydro/compat.hpp"
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

// Mach number |u|/c. Velocities are the container frame's, i.e. relative to the plate (BD11 §IV).
template <class View>
KOKKOS_INLINE_FUNCTION double mach_number(const View& W, int k, int j, int i) {
  const double u2 =
      W(PVX, k, j, i) * W(PVX, k, j, i) + W(PVY, k, j, i) * W(PVY, k, j, i) + W(PVZ, k, j, i) * W(PVZ, k, j, i);
  return kmath::sqrt(u2) / W(PC, k, j, i);
}

// dp/dx_D by the centred difference; inv_d = 1/spacing, or 0 for an inactive direction (no
// neighbours to difference: the gradient is 0). The wall ghosts are hydrostatic, so at the plate
// dp/dz is the layer's own.
template <int D, class View>
KOKKOS_INLINE_FUNCTION double pressure_gradient(const View& W, int k, int j, int i, double inv_d) {
  if (inv_d == 0.0) return 0.0;
  const int dk = D == 2, dj = D == 1, di = D == 0;
  return (W(PP, k + dk, j + dj, i + di) - W(PP, k - dk, j - dj, i - di)) * 0.5 * inv_d;
}

}  // namespace granhydro
