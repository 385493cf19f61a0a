#include "granhydro/diagnostics/totals.hpp"

#include "granhydro/diagnostics/cell_quantities.hpp"

#include <cmath>

#include "granhydro/diagnostics/mass_percentile.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

struct SumTotals {
  Array4 U;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& m, double& px, double& py,
                                         double& pz, double& e, double& ek) const {
    const double n = U(IDN, k, j, i);
    m += n;
    px += U(IMX, k, j, i);
    py += U(IMY, k, j, i);
    pz += U(IMZ, k, j, i);
    e += U(IEN, k, j, i);
    ek += 0.5 *
          (U(IMX, k, j, i) * U(IMX, k, j, i) + U(IMY, k, j, i) * U(IMY, k, j, i) + U(IMZ, k, j, i) * U(IMZ, k, j, i)) /
          n;
  }
};

KOKKOS_INLINE_FUNCTION double cell_quantity(const Array4& W, CellQuantity q, int k, int j, int i, double idx,
                                            double idz) {
  switch (q) {
    case CellQuantity::mach: return mach_number(W, k, j, i);
    case CellQuantity::abs_dpdx: return dabs(pressure_gradient<0>(W, k, j, i, idx));
    case CellQuantity::abs_dpdz: return dabs(pressure_gradient<2>(W, k, j, i, idz));
    default: return dabs(W(PVX, k, j, i));
  }
}

// One quantity of a cell, weighted by the cell's mass (n: the cells' volumes are equal).
struct OneQuantity {
  static constexpr int kQuantities = 1, kSums = 0;
  Array4 W;
  CellQuantity q;
  double idx, idz;
  KOKKOS_INLINE_FUNCTION double mass(int k, int j, int i) const { return W(PN, k, j, i); }
  KOKKOS_INLINE_FUNCTION void values(int k, int j, int i, double* v) const {
    v[0] = cell_quantity(W, q, k, j, i, idx, idz);
  }
  KOKKOS_INLINE_FUNCTION void sums(int, int, int, double*) const {}
};

// The z-momentum flux through the plate and ceiling faces: the force each wall exerts on the
// grains (per face area; >= 0 means pushing, since a wall can only push). Walked over the plate's
// faces; the ceiling's face above each is nz faces up.
struct SumWallFlux {
  Array4 Fz;
  int nz;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& bottom, double& top) const {
    bottom += Fz(IMZ, k, j, i);
    top += Fz(IMZ, k + nz, j, i);
  }
};

Box plate_faces(const Grid& gr) {
  Box plate = gr.interior();
  plate.nk = 1;
  return plate;
}

}  // namespace

WallForces wall_forces(const Fields& f) {
  const Grid& gr = f.grid;
  if (!gr.active(2)) return WallForces{};
  double sums[kWallFluxSums] = {0, 0};
  // reduce_each_flat_cell: the order of summation the history's plate force has always had
  reduce_each_flat_cell("wall_forces", plate_faces(gr), SumWallFlux{f.F[2], gr.nz}, sums[0], sums[1]);
  return wall_forces_of(gr, sums);
}

void wall_flux_sums(const Fields& f, const DeviceSums<>& sums) {
  const Grid& gr = f.grid;
  if (gr.active(2))
    reduce_each_flat_cell_into<kWallFluxSums>("wall_forces", plate_faces(gr), SumWallFlux{f.F[2], gr.nz}, sums);
}

WallForces wall_forces_of(const Grid& gr, const double* sums) {
  WallForces w;
  if (!gr.active(2)) return w;
  const double area = gr.dx * gr.dy;
  w.plate = sums[0] * area;
  w.ceiling = sums[1] * area;
  return w;
}

Totals totals(const Fields& f) {
  Totals t;
  // reduce_each_flat_cell: the order of summation the history's totals have always had
  reduce_each_flat_cell("totals", f.grid.interior(), SumTotals{f.U}, t.mass, t.momentum[0], t.momentum[1],
                        t.momentum[2], t.energy, t.kinetic);
  const double vol = f.grid.cell_volume();
  t.mass *= vol;
  for (double& p : t.momentum) p *= vol;
  t.energy *= vol;
  t.kinetic *= vol;
  return t;
}

double mass_fraction_maximum(const Fields& f, CellQuantity q, double fraction, const Communicator& comm) {
  const Grid& gr = f.grid;
  const double idx = gr.active(0) ? 1.0 / gr.dx : 0.0, idz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  return mass_fraction_maxima<ExecSpace>(OneQuantity{f.W, q, idx, idz}, gr.interior(), fraction, comm).value[0];
}

}  // namespace granhydro
