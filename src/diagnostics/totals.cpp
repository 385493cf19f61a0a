#include "granhydro/diagnostics/totals.hpp"

#include <cmath>

namespace granhydro {
namespace {

struct SumTotals {
  Array4 U;
  Box box;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& m, double& px, double& py, double& pz,
                                         double& e, double& ek) const {
    int k, j, i;
    box.index(id, k, j, i);
    const double n = U(IDN, k, j, i);
    m += n;
    px += U(IMX, k, j, i);
    py += U(IMY, k, j, i);
    pz += U(IMZ, k, j, i);
    e += U(IEN, k, j, i);
    ek += 0.5 * (U(IMX, k, j, i) * U(IMX, k, j, i) + U(IMY, k, j, i) * U(IMY, k, j, i) +
                 U(IMZ, k, j, i) * U(IMZ, k, j, i)) / n;
  }
};

KOKKOS_INLINE_FUNCTION double cell_quantity(const Array4& W, CellQuantity q, int k, int j, int i, double idx,
                                            double idz) {
  switch (q) {
    case CellQuantity::mach: {
      const double u2 = W(PVX, k, j, i) * W(PVX, k, j, i) + W(PVY, k, j, i) * W(PVY, k, j, i) +
                        W(PVZ, k, j, i) * W(PVZ, k, j, i);
      return kmath::sqrt(u2) / W(PC, k, j, i);
    }
    case CellQuantity::abs_dpdx:
      if (idx == 0.0) return 0.0;  // inactive x: no neighbours to difference
      return dabs(W(PP, k, j, i + 1) - W(PP, k, j, i - 1)) * 0.5 * idx;
    case CellQuantity::abs_dpdz:
      if (idz == 0.0) return 0.0;
      return dabs(W(PP, k + 1, j, i) - W(PP, k - 1, j, i)) * 0.5 * idz;
    default: return dabs(W(PVX, k, j, i));
  }
}

struct MassAbove {
  Array4 W;
  Box box;
  CellQuantity q;
  double threshold, idx, idz;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& m) const {
    int k, j, i;
    box.index(id, k, j, i);
    if (cell_quantity(W, q, k, j, i, idx, idz) >= threshold) m += W(PN, k, j, i);
  }
};

struct MaxQuantity {
  Array4 W;
  Box box;
  CellQuantity q;
  double idx, idz;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& m) const {
    int k, j, i;
    box.index(id, k, j, i);
    m = dmax(m, cell_quantity(W, q, k, j, i, idx, idz));
  }
};

}  // namespace

Totals totals(const Fields& f) {
  Totals t;
  SumTotals k{f.U, f.grid.interior()};
  Kokkos::parallel_reduce("totals", Policy(0, k.box.size()), k, t.mass, t.momentum[0],
                          t.momentum[1], t.momentum[2], t.energy, t.kinetic);
  const double vol = f.grid.cell_volume();
  t.mass *= vol;
  for (double& p : t.momentum) p *= vol;
  t.energy *= vol;
  t.kinetic *= vol;
  return t;
}

double mass_fraction_maximum(const Fields& f, CellQuantity q, double fraction) {
  const Grid& gr = f.grid;
  const double idx = gr.active(0) ? 1.0 / gr.dx : 0.0, idz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  const Box box = gr.interior();
  const auto policy = Policy(0, box.size());
  double total = 0, hi = 0;
  Kokkos::parallel_reduce("mass_above", policy, MassAbove{f.W, box, q, -1.0, idx, idz}, total);
  Kokkos::parallel_reduce("max_quantity", policy, MaxQuantity{f.W, box, q, idx, idz}, Kokkos::Max<double>(hi));
  const double want = fraction * total;
  double lo = 0.0;
  // invariant: mass(q >= lo) >= want; shrink [lo, hi] to a relative width of 1e-6
  for (int it = 0; it < 60 && hi - lo > 1e-6 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    double m = 0;
    Kokkos::parallel_reduce("mass_above", policy, MassAbove{f.W, box, q, mid, idx, idz}, m);
    (m >= want ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace granhydro
