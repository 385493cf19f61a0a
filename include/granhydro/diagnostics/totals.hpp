#pragma once
// Global sums and the mass-weighted "1% of the layer's mass" maxima of BD11 §IV.
#include <cstddef>

#include "granhydro/mesh/fields.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/parallel/communicator.hpp"

namespace granhydro {

struct Totals {
  double mass = 0;  // sum n dV
  double momentum[3] = {0, 0, 0};
  double energy = 0;  // sum E dV (kinetic + thermal, no potential)
  double kinetic = 0;
};

Totals totals(const Fields& f);

// Force of the plate and of the ceiling on the grains, from the z-momentum flux through the wall
// faces last written into Fields::F[2] (both >= 0: a wall pushes, it never pulls). The plate's
// pushes up, the ceiling's down.
struct WallForces {
  double plate = 0, ceiling = 0;
};
WallForces wall_forces(const Fields& f);
// The same in two halves, so that the sums can wait on the device (driver/split_step.cpp):
// wall_flux_sums leaves the plate's and the ceiling's face sums in `sums` (kWallFluxSums doubles
// in the kernels' memory), wall_forces_of turns them, read back, into the forces.
inline constexpr std::size_t kWallFluxSums = 2;
void wall_flux_sums(const Fields& f, const DeviceSums<>& sums);
WallForces wall_forces_of(const Grid& g, const double* sums);

// Quantities of the 1%-of-mass statistic, evaluated per cell from W.
enum class CellQuantity { mach, abs_dpdx, abs_dpdz, abs_ux };

// The largest cell value q* such that the cells with q >= q* hold at least `fraction` of the total
// mass (a mass-weighted upper percentile; BD11 takes fraction = 0.01), exact: histogram refinement
// on the device, then the last <= 512 cells sorted on the host (diagnostics/mass_percentile.hpp), so
// no field leaves the device. fraction <= 0 gives the largest value, >= 1 the smallest; no mass, 0.
// W must be current and its ghosts filled (gradients use them). comm: the ranks of a decomposed
// run, over which it is taken (default: this one).
double mass_fraction_maximum(const Fields& f, CellQuantity q, double fraction = 0.01,
                             const Communicator& comm = Communicator());

}  // namespace granhydro
