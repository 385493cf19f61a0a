#pragma once
// The host-side walk over the interior cells that every copy between a host array and the solver's
// padded layout makes (set-ups, snapshots, checkpoints, tests): fn(K, J, I, c) with (K, J, I) the
// padded array index and c = (k*ny + j)*nx + i the cell's index in the unpadded, i-fastest order
// the io/ layer and the tests use. Host code only; kernels use mesh/loops.hpp.
#include "granhydro/mesh/grid.hpp"

namespace granhydro {

template <class Fn>
void for_each_interior_cell(const Grid& gr, Fn&& fn) {
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) fn(k + gr.gz, j + gr.gy, i + gr.gx, (long(k) * gr.ny + j) * gr.nx + i);
}

}  // namespace granhydro
