#include "granhydro/diagnostics/snapshot_fields.hpp"

#include "granhydro/diagnostics/cell_quantities.hpp"
#include "granhydro/mesh/interior_walk.hpp"

namespace granhydro {

GridShape grid_shape(const Grid& g) { return GridShape{g.nx, g.ny, g.nz, g.dx, g.dy, g.dz}; }

FileBlock file_block(const Grid& block, const Grid& whole, int comm) {
  FileBlock b;
  b.whole = grid_shape(whole);
  b.ox = block.ox;
  b.oy = block.oy;
  b.nx = block.nx;
  b.ny = block.ny;
  b.comm = comm;
  return b;
}

const std::vector<std::string>& snapshot_field_names() {
  static const std::vector<std::string> names = {"nu", "ux", "uy", "uz", "T", "p", "Ma", "dpdx", "dpdz"};
  return names;
}

std::vector<HostField> snapshot_fields(const Fields& f, const Granular& g) {
  const Grid& gr = f.grid;
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.W);
  std::vector<HostField> out;
  for (const auto& n : snapshot_field_names()) out.push_back(HostField{n, std::vector<double>(gr.cells())});
  const double idx = gr.active(0) ? 1.0 / gr.dx : 0.0, idz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  for_each_interior_cell(gr, [&](int K, int J, int I, long c) {
    out[0].data[c] = g.volume_fraction(W(PN, K, J, I));
    out[1].data[c] = W(PVX, K, J, I);
    out[2].data[c] = W(PVY, K, J, I);
    out[3].data[c] = W(PVZ, K, J, I);
    out[4].data[c] = W(PT, K, J, I);
    out[5].data[c] = W(PP, K, J, I);
    out[6].data[c] = mach_number(W, K, J, I);
    out[7].data[c] = pressure_gradient<0>(W, K, J, I, idx);
    out[8].data[c] = pressure_gradient<2>(W, K, J, I, idz);
  });
  return out;
}

}  // namespace granhydro
