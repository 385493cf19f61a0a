#include "granhydro/numerics/primitives.hpp"

#include <cmath>

#include "granhydro/numerics/positivity.hpp"

namespace granhydro {
namespace {

struct ConsToPrim {
  Array4 U, W;
  Box box;
  Granular g;
  double n_floor, T_floor, vol;

  KOKKOS_INLINE_FUNCTION void operator()(const long idx, double& nu_cells, double& mass, double& T_cells,
                                         double& energy, double& cap, double& bad) const {
    int k, j, i;
    box.index(idx, k, j, i);
    double n = U(IDN, k, j, i);
    const double mx = U(IMX, k, j, i), my = U(IMY, k, j, i), mz = U(IMZ, k, j, i);
    double E = U(IEN, k, j, i);
    if (!(n > 0.0) || !is_finite(n) || !is_finite(mx) || !is_finite(my) || !is_finite(mz) || !is_finite(E)) {
      bad += 1.0;
      n = n_floor;  // keep the rest of the sweep finite; the driver stops the run
      E = 1.5 * n * T_floor;
    }
    if (n < n_floor) {
      // Raise density at fixed velocity and temperature: momentum and energy grow with it.
      const double s = n_floor / n;
      nu_cells += 1.0;
      mass += (n_floor - n) * vol;
      energy += (s - 1.0) * E * vol;
      n = n_floor;
      U(IDN, k, j, i) = n;
      U(IMX, k, j, i) = mx * s;
      U(IMY, k, j, i) = my * s;
      U(IMZ, k, j, i) = mz * s;
      E *= s;
      U(IEN, k, j, i) = E;
    }
    const double ux = U(IMX, k, j, i) / n, uy = U(IMY, k, j, i) / n, uz = U(IMZ, k, j, i) / n;
    const double ekin = 0.5 * n * (ux * ux + uy * uy + uz * uz);
    double T = (E - ekin) / (1.5 * n);
    if (!(T >= T_floor)) {
      T_cells += 1.0;
      const double Enew = ekin + 1.5 * n * T_floor;
      energy += (Enew - E) * vol;
      T = T_floor;
      U(IEN, k, j, i) = Enew;
    }
    if (g.volume_fraction(n) > g.nu_cap) cap += 1.0;
    double p, c;
    const double g0 = g.pressure_and_sound_speed(n, T, p, c);
    const Transport t = g.transport_given_g0(n, T, g0);
    W(PN, k, j, i) = n;
    W(PVX, k, j, i) = ux;
    W(PVY, k, j, i) = uy;
    W(PVZ, k, j, i) = uz;
    W(PT, k, j, i) = T;
    W(PP, k, j, i) = p;
    W(PC, k, j, i) = c;
    W(PMU, k, j, i) = t.mu;
    W(PLAM, k, j, i) = t.lambda;
    W(PKAP, k, j, i) = t.kappa;
    W(PGAM, k, j, i) = g.collisional_loss_given_g0(n, T, g0);
  }
};

}  // namespace

FloorReport compute_primitives(const Fields& f, const Granular& g, const FloorConfig& floors) {
  const Box box = f.grid.interior();
  ConsToPrim kernel{f.U, f.W, box, g, g.number_density(floors.nu_floor), floors.T_floor, f.grid.cell_volume()};
  FloorReport r;
  Kokkos::parallel_reduce("primitives", Policy(0, box.size()), kernel, r.nu_floor_cells,
                          r.mass_added, r.T_floor_cells, r.energy_added, r.cap_cells, r.bad_cells);
  return r;
}

BadCell find_bad_cell(const Fields& f) {
  auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.U);
  const Grid& gr = f.grid;
  BadCell b;
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        double u[kNCons];
        for (int v = 0; v < kNCons; ++v) u[v] = U(v, k + gr.gz, j + gr.gy, i + gr.gx);
        if (!admissible(u)) {  // non-finite, n <= 0 or negative internal energy
          b.i = i; b.j = j; b.k = k;
          for (int v = 0; v < kNCons; ++v) b.u[v] = U(v, k + gr.gz, j + gr.gy, i + gr.gx);
          return b;
        }
      }
  return b;
}

}  // namespace granhydro
