#pragma once
// Stencil access shared by the face-flux kernels: a variable at an offset along one direction.
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

// W(v, ...) at offset s cells along direction D from (k, j, i).
template <int D>
KOKKOS_INLINE_FUNCTION double at(const Array4& W, int v, int k, int j, int i, int s) {
  if constexpr (D == 0)
    return W(v, k, j, i + s);
  else if constexpr (D == 1)
    return W(v, k, j + s, i);
  else
    return W(v, k + s, j, i);
}

}  // namespace granhydro
