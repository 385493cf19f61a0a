// The host's traffic with the device state: a state set from a function of position (tests,
// custom set-ups), the interior arrays read back (primitives, the conserved state, gathered from
// every rank of a decomposed run) and a restart's state restored. Nothing here runs per step.
#include "granhydro/driver/simulation.hpp"
#include "granhydro/mesh/interior_walk.hpp"

namespace granhydro {

namespace {
using HostArray = Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace>;
}  // namespace

void Simulation::set_state(const StateFunction& fn) {
  const Grid& gr = fields_.grid;
  HostArray h("U_set", int(kNCons), gr.NZ(), gr.NY(), gr.NX());
  for_each_interior_cell(gr, [&](int K, int J, int I, long) {
    const PointState s =
        fn((I - gr.gx + gr.ox + 0.5) * gr.dx, (J - gr.gy + gr.oy + 0.5) * gr.dy, (K - gr.gz + 0.5) * gr.dz);
    h(IDN, K, J, I) = s.n;
    h(IMX, K, J, I) = s.n * s.u[0];
    h(IMY, K, J, I) = s.n * s.u[1];
    h(IMZ, K, J, I) = s.n * s.u[2];
    h(IEN, K, J, I) = 0.5 * s.n * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]) + 1.5 * s.n * s.T;
  });
  Kokkos::deep_copy(fields_.U, h);
  refresh_primitives(t_);
  diag_.state_step = -1;  // a new state at the same step
}

std::vector<double> Simulation::primitive(int var) {
  const Grid& gr = fields_.grid;
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.W);
  std::vector<double> out(gr.cells());
  for_each_interior_cell(gr, [&](int K, int J, int I, long c) { out[c] = W(var, K, J, I); });
  return gather_whole(out, 1);
}

std::vector<double> Simulation::gather_whole(const std::vector<double>& block, int nvar, bool root_only) const {
  if (comm_.size() == 1) return block;
  // rank after rank, each its block
  const std::vector<double> all = root_only ? comm_.gather(block) : comm_.all_gather(block);
  if (all.empty()) return {};  // root_only, not rank 0
  const Grid& w = whole_;
  std::vector<double> out(size_t(nvar) * w.cells());
  size_t at = 0;
  for (int r = 0; r < comm_.size(); ++r) {
    const Block b = decomposition_.block_of(r, w.nx, w.ny);
    for (int v = 0; v < nvar; ++v)
      for (int k = 0; k < w.nz; ++k)
        for (int j = 0; j < b.ny; ++j)
          for (int i = 0; i < b.nx; ++i)
            out[((size_t(v) * w.nz + k) * w.ny + (j + b.oy)) * w.nx + (i + b.ox)] = all[at++];
  }
  return out;
}

std::vector<double> Simulation::conserved(bool root_only) const {
  return gather_whole(conserved_block(), kNCons, root_only);
}

std::vector<double> Simulation::conserved_block() const {
  const Grid& gr = fields_.grid;
  auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.U);
  std::vector<double> out(kNCons * gr.cells());
  const long cells = gr.cells();
  for (int v = 0; v < kNCons; ++v)
    for_each_interior_cell(gr, [&](int K, int J, int I, long c) { out[v * cells + c] = U(v, K, J, I); });
  return out;
}

void Simulation::restore(const std::vector<double>& u, double t, long step, double dt_last, const Counters& c) {
  const Grid& gr = fields_.grid;
  const Grid& w = whole_;
  // The whole state, or this rank's block of it (the same thing unless decomposed).
  const bool block = u.size() == size_t(kNCons) * gr.cells();
  if (!block && u.size() != size_t(kNCons) * w.cells())
    throw SolverError("restore: state has " + std::to_string(u.size()) + " values, the grid needs " +
                      std::to_string(kNCons * w.cells()) + " (or this rank's block, " +
                      std::to_string(kNCons * gr.cells()) + ")");
  HostArray h("U_restore", int(kNCons), gr.NZ(), gr.NY(), gr.NX());
  const long cells = gr.cells();
  for (int v = 0; v < kNCons; ++v)
    for_each_interior_cell(gr, [&](int K, int J, int I, long cell) {
      const size_t i = size_t(I - gr.gx + gr.ox), j = size_t(J - gr.gy + gr.oy), k = size_t(K - gr.gz);
      h(v, K, J, I) = block ? u[size_t(v * cells + cell)] : u[((size_t(v) * w.nz + k) * w.ny + j) * w.nx + i];
    });
  Kokkos::deep_copy(fields_.U, h);
  t_ = t;
  step_ = step;
  dt_last_ = dt_last;
  const Counters keep = c;
  refresh_primitives(t_);  // a restored state is never below its floors, so this adds nothing
  counters_ = keep;
  diag_.state_step = -1;
}

}  // namespace granhydro
