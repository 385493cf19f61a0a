#include "granhydro/diagnostics/totals.hpp"

#include "granhydro/diagnostics/cell_quantities.hpp"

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
    case CellQuantity::mach: return mach_number(W, k, j, i);
    case CellQuantity::abs_dpdx: return dabs(pressure_gradient<0>(W, k, j, i, idx));
    case CellQuantity::abs_dpdz: return dabs(pressure_gradient<2>(W, k, j, i, idz));
    default: return dabs(W(PVX, k, j, i));
  }
}

// Total mass and the largest value of q, in one pass.
struct MassAndMax {
  Array4 W;
  Box box;
  CellQuantity q;
  double idx, idz;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& m, double& hi) const {
    int k, j, i;
    box.index(id, k, j, i);
    m += W(PN, k, j, i);
    hi = dmax(hi, cell_quantity(W, q, k, j, i, idx, idz));
  }
};

// Mass-weighted histogram of q: kBins bins over [lo, hi) and one more for q >= hi (the mass
// above the range), an array reduction, so the whole selection runs on the device.
constexpr int kBins = 64;
struct MassHistogram {
  using value_type = double[];
  using size_type = unsigned;
  size_type value_count = kBins + 1;
  Array4 W;
  Box box;
  CellQuantity q;
  double lo, hi, inv_width, idx, idz;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, value_type h) const {
    int k, j, i;
    box.index(id, k, j, i);
    const double x = cell_quantity(W, q, k, j, i, idx, idz);
    if (!(x >= lo)) return;
    if (x >= hi) {
      h[kBins] += W(PN, k, j, i);
      return;
    }
    const double b = (x - lo) * inv_width;  // < kBins up to round-off at the top edge
    h[b < double(kBins - 1) ? int(b) : kBins - 1] += W(PN, k, j, i);
  }
  KOKKOS_INLINE_FUNCTION void init(value_type h) const {
    for (int b = 0; b <= kBins; ++b) h[b] = 0.0;
  }
#if KOKKOS_VERSION < 40000
  KOKKOS_INLINE_FUNCTION void join(volatile value_type dst, const volatile value_type src) const {
#else
  KOKKOS_INLINE_FUNCTION void join(value_type dst, const value_type src) const {
#endif
    for (int b = 0; b <= kBins; ++b) dst[b] += src[b];
  }
};

// The z-momentum flux through the plate and ceiling faces: the force each wall exerts on the
// grains (per face area; >= 0 means pushing, since a wall can only push).
struct SumWallFlux {
  Array4 Fz;
  int kbot, ktop, i0, j0, ni;
  KOKKOS_INLINE_FUNCTION void operator()(const long id, double& bottom, double& top) const {
    const int i = i0 + int(id % ni), j = j0 + int(id / ni);
    bottom += Fz(IMZ, kbot, j, i);
    top += Fz(IMZ, ktop, j, i);
  }
};

}  // namespace

WallForces wall_forces(const Fields& f) {
  const Grid& gr = f.grid;
  WallForces w;
  if (!gr.active(2)) return w;
  const Box in = gr.interior();
  SumWallFlux k{f.F[2], gr.gz, gr.gz + gr.nz, in.i0, in.j0, in.ni};
  Kokkos::parallel_reduce("wall_forces", Policy(0, long(in.ni) * in.nj), k, w.plate, w.ceiling);
  const double area = gr.dx * gr.dy;
  w.plate *= area;
  w.ceiling *= area;
  return w;
}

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
  Kokkos::parallel_reduce("mass_and_max", policy, MassAndMax{f.W, box, q, idx, idz}, total,
                          Kokkos::Max<double>(hi));
  const double want = fraction * total;
  // Histogram refinement: each level bins [lo, hi) into 64 and keeps the bin where the mass
  // above reaches `want`; four levels narrow it to 64^-4 = 6e-8 of the maximum. Invariant:
  // mass(q >= lo) >= want, and the answer lies in [lo, hi].
  double lo = 0.0;
  for (int level = 0; level < 4 && hi > lo; ++level) {
    const double width = (hi - lo) / kBins;
    double h[kBins + 1];
    Kokkos::parallel_reduce("mass_histogram", policy,
                            MassHistogram{kBins + 1, f.W, box, q, lo, hi, 1.0 / width, idx, idz}, h);
    double cum = h[kBins];  // mass with q >= hi
    if (cum >= want) return hi;  // e.g. the maximum itself holds the fraction
    int bin = 0;
    for (int b = kBins - 1; b >= 0; --b) {
      if (cum + h[b] >= want) {
        bin = b;
        break;
      }
      cum += h[b];
    }
    const double new_lo = lo + bin * width;
    hi = bin == kBins - 1 ? hi : lo + (bin + 1) * width;
    lo = new_lo;
  }
  return lo;
}

}  // namespace granhydro
