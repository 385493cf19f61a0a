#include "granhydro/diagnostics/snapshot_fields.hpp"

#include <cmath>

namespace granhydro {

GridShape grid_shape(const Grid& g) { return GridShape{g.nx, g.ny, g.nz, g.dx, g.dy, g.dz}; }

const std::vector<std::string>& snapshot_field_names() {
  static const std::vector<std::string> names = {"nu", "ux", "uy", "uz", "T", "p", "Ma", "dpdx", "dpdz"};
  return names;
}

std::vector<HostField> snapshot_fields(const Fields& f, const Granular& g) {
  const Grid& gr = f.grid;
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.W);
  std::vector<HostField> out;
  for (const auto& n : snapshot_field_names()) out.push_back(HostField{n, std::vector<double>(gr.cells())});
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const int K = k + gr.gz, J = j + gr.gy, I = i + gr.gx;
        const long c = (long(k) * gr.ny + j) * gr.nx + i;
        const double ux = W(PVX, K, J, I), uy = W(PVY, K, J, I), uz = W(PVZ, K, J, I);
        out[0].data[c] = g.volume_fraction(W(PN, K, J, I));
        out[1].data[c] = ux;
        out[2].data[c] = uy;
        out[3].data[c] = uz;
        out[4].data[c] = W(PT, K, J, I);
        out[5].data[c] = W(PP, K, J, I);
        out[6].data[c] = std::sqrt(ux * ux + uy * uy + uz * uz) / W(PC, K, J, I);
        out[7].data[c] = gr.active(0) ? (W(PP, K, J, I + 1) - W(PP, K, J, I - 1)) / (2 * gr.dx) : 0.0;
        out[8].data[c] = gr.active(2) ? (W(PP, K + 1, J, I) - W(PP, K - 1, J, I)) / (2 * gr.dz) : 0.0;
      }
  return out;
}

}  // namespace granhydro
