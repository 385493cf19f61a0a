#pragma once
// BD11 §IV's measures of the layer at one time, all on the device: the 1%-of-mass maxima of Ma,
// |dp/dz| and |dp/dx|, the mean |u_x| by mass and over the layer's cells, and the centre of mass,
// in the passes of one exact percentile search for the three (diagnostics/mass_percentile.hpp).
// Header-only, a template on the execution space, so a test can run it on every backend built.
#include "granhydro/diagnostics/cell_quantities.hpp"
#include "granhydro/diagnostics/mass_percentile.hpp"
#include "granhydro/diagnostics/step_diagnostics.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

// A cell belongs to the layer, for the volume average of |u_x|, when its volume fraction is at
// least this. BD11 averages "at all times and all locations" without saying over what volume; the
// plain box average would be the dilute gas's (most of the 160 sigma box), so the volume average is
// over the cells the layer fills. In BD11's quasi-2D box (Delta = sigma, cycles 1-2) nu >= 0.01
// takes 7-15 rows, a row or two beyond the dense layer's edges, holding 99.4-99.9% of the mass at
// every phase, while the gas above sits at the floor (1e-6).
constexpr double kLayerNu = 0.01;

// The three percentile quantities of a cell, and the sums of the means, in the percentile's first
// pass: the whole measure costs one pass more than the three maxima alone would.
struct LayerStatistics {
  static constexpr int kQuantities = 3;  // Ma, |dp/dz|, |dp/dx|
  static constexpr int kSums = 4;        // sum n|u_x|, sum n z, layer cells, sum over them of |u_x|
  Array4 W;
  double idx, idz;  // 1/spacing, 0 for an inactive direction (no gradient)
  double dz, z0;    // cell height, and the centre of array row k = 0 above the plate
  double n_layer;   // number density of kLayerNu
  KOKKOS_INLINE_FUNCTION double mass(int k, int j, int i) const { return W(PN, k, j, i); }
  KOKKOS_INLINE_FUNCTION void values(int k, int j, int i, double* q) const {
    q[0] = mach_number(W, k, j, i);
    q[1] = dabs(pressure_gradient<2>(W, k, j, i, idz));
    q[2] = dabs(pressure_gradient<0>(W, k, j, i, idx));
  }
  KOKKOS_INLINE_FUNCTION void sums(int k, int j, int i, double* s) const {
    const double n = W(PN, k, j, i), ux = dabs(W(PVX, k, j, i));
    s[0] += n * ux;
    s[1] += n * (z0 + k * dz);
    const bool layer = n >= n_layer;
    s[2] += layer ? 1.0 : 0.0;
    s[3] += layer ? ux : 0.0;
  }
};

// The mass at or above a Mach number, the part of it in the plate's row of cells (array row k_plate)
// and the cells holding it: where the 1%-mass Ma_max sits.
struct MachAboveMass {
  Array4 W;
  double ma;
  int k_plate;
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& above, double& wall, double& cells) const {
    if (!(mach_number(W, k, j, i) >= ma)) return;
    const double n = W(PN, k, j, i);
    above += n;
    wall += k == k_plate ? n : 0.0;
    cells += 1.0;
  }
};

// Fills the layer statistics of d (not the wall forces) from W, which must be current with its
// ghosts filled; `fraction` is the percentile's share of the mass (BD11: 0.01). Space: the
// execution space (the solver's; tests run the others built too).
// comm: the ranks of a decomposed run, over which the statistics are taken (default: this one).
// guesses: the last call's answers, tried first and updated (a run keeps one between its steps).
using LayerGuesses = PercentileGuesses<LayerStatistics::kQuantities>;
template <class Space = ExecSpace>
void layer_diagnostics(const Fields& f, const Granular& g, double fraction, StepDiagnostics& d,
                       const Communicator& comm = Communicator(), bool plate = true, LayerGuesses* guesses = nullptr) {
  const Grid& gr = f.grid;
  const LayerStatistics s{f.W,
                          gr.active(0) ? 1.0 / gr.dx : 0.0,
                          gr.active(2) ? 1.0 / gr.dz : 0.0,
                          gr.dz,
                          (0.5 - gr.gz) * gr.dz,
                          g.number_density(kLayerNu)};
  const auto r = mass_fraction_maxima<Space>(s, gr.interior(), fraction, comm, guesses);
  d.ma_1pct = r.value[0];
  d.dpdz_1pct = r.value[1];
  d.dpdx_1pct = r.value[2];
  const double mass = r.mass > 0 ? r.mass : 1.0;
  d.ux_mass = r.sums[0] / mass;
  d.z_cm = r.sums[1] / mass;
  d.layer_cells = r.sums[2];
  d.ux_layer = r.sums[2] > 0 ? r.sums[3] / r.sums[2] : 0.0;
  // One pass more: how much of the selected mass (Ma >= the statistic) is in the plate's row.
  double at[3] = {0, 0, 0};
  if (plate && gr.active(2) && r.mass > 0)
    reduce_each_row<Space>("mach_wall_share", gr.interior(), row_sums<3>(MachAboveMass{f.W, d.ma_1pct, gr.gz}), at[0],
                           at[1], at[2]);
  comm.sum(at, 3);
  d.ma_1pct_wall_share = at[0] > 0 ? at[1] / at[0] : 0.0;
}

}  // namespace granhydro
