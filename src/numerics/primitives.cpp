#include "granhydro/numerics/primitives.hpp"

#include <cmath>

#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/positivity.hpp"

namespace granhydro {
namespace {

// C: the transport closure (physics/closures.hpp), chosen once per launch.
template <class C>
struct ConsToPrim {
  Array4 U, W, cache;
  Granular g;
  double n_floor, T_floor, vol;
  bool reuse;      // take x from the cache where n is the cached one
  double x_floor;  // g0's pow at the density floor (g0_power of its volume fraction)

  // Host backends: one (k, j) row per launch index (mesh/loops.hpp, reduce_each_row), so no index
  // is decoded per cell (two 64-bit divisions per cell were a third of this kernel) and the counters
  // are summed in registers, then added; device backends: one cell per index, counted directly.
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1, double& nu_cells, double& mass,
                                  double& T_cells, double& energy, double& cap, double& bad) const {
    double c[6] = {0, 0, 0, 0, 0, 0};
    row_counts(k, j, i0, i1, c);
    nu_cells += c[0];
    mass += c[1];
    T_cells += c[2];
    energy += c[3];
    cap += c[4];
    bad += c[5];
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& nu_cells, double& mass,
                                         double& T_cells, double& energy, double& cap, double& bad) const {
    cell(k, j, i, nu_cells, mass, T_cells, energy, cap, bad);
  }

  // A row on a host backend, in chunks and in four loops, so that the two loops doing the work
  // vectorise: (1) flag the cells that are bad, lie past the cap or need the temperature floor, and
  // those that need only the density floor (the dilute gas above a layer: about a third of a tall
  // box, every pass), whose floored state it forms as cell() does; (2) the pow of g0 for every cell (a library
  // call, scalar), or with reuse the cached one where n is the cached n, or the floor density's,
  // taken once a launch, and the cache updated; (3) primitives and cell_eos_below_cap_with from it,
  // vectorised; (4) the flagged cells again through cell(), which applies the floors and counts,
  // and the density floor's counts and its U, written back, in the cells' order.
  // (3) and (4) give bit for bit what cell() gives for the cells they keep.
  KOKKOS_FORCEINLINE_FUNCTION void row_counts(const int k, const int j, const int i0, const int i1, double c[6]) const {
#if defined(KOKKOS_ENABLE_DEBUG_BOUNDS_CHECK)
    for (int i = i0; i < i1; ++i) cell(k, j, i, c[0], c[1], c[2], c[3], c[4], c[5]);
#else
    const ConsToPrim self = *this;  // stores to W cannot alias a local: parameters stay in registers
    const long su = long(U.stride(0)), sw = long(W.stride(0));
    double* const u = &U(0, k, j, 0);
    double* const w = &W(0, k, j, 0);
    double* const key = &cache(0, k, j, 0);
    double* const cached_x = &cache(1, k, j, 0);
    constexpr int kChunk = 64;
    for (int c0 = i0; c0 < i1; c0 += kChunk) {
      const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
      // special: cell() takes the cell; floored: only the density floor, taken here (its mass
      // and energy added in dm, dE)
      double nu[kChunk], x[kChunk], special[kChunk], floored[kChunk], dm[kChunk], dE[kChunk];
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) {
        const double n0 = u[i], mx0 = u[su + i], my0 = u[2 * su + i], mz0 = u[3 * su + i], E0 = u[4 * su + i];
        // x - x == 0 exactly when x is finite (is_finite without its &&), and & rather than &&:
        // no branches, so the loop stays vectorisable
        const bool finite =
            (n0 - n0 == 0.0) & (mx0 - mx0 == 0.0) & (my0 - my0 == 0.0) & (mz0 - mz0 == 0.0) & (E0 - E0 == 0.0);
        // cell()'s density floor: n raised at fixed u and T
        const bool lift = finite & (n0 > 0.0) & (n0 < self.n_floor);
        const double s = self.n_floor / n0;
        const double n = lift ? self.n_floor : n0;
        const double E = lift ? E0 * s : E0;
        const double inv_n = 1.0 / n;
        const double ux = (lift ? mx0 * s : mx0) * inv_n, uy = (lift ? my0 * s : my0) * inv_n,
                     uz = (lift ? mz0 * s : mz0) * inv_n;
        const double T = (E - 0.5 * n * (ux * ux + uy * uy + uz * uz)) * ((2.0 / 3.0) * inv_n);
        const double v = self.g.volume_fraction(n);
        const bool plain = finite & (n0 > 0.0) & (T >= self.T_floor) & !(v > self.g.nu_cap);
        special[i - c0] = plain ? 0.0 : 1.0;
        floored[i - c0] = plain & lift ? 1.0 : 0.0;
        dm[i - c0] = (self.n_floor - n0) * self.vol;
        dE[i - c0] = (s - 1.0) * E0 * self.vol;
        nu[i - c0] = plain ? v : 0.5 * self.g.nu_cap;  // a harmless argument for the pow
      }
      for (int i = c0; i < c1; ++i) {
        const bool plain = special[i - c0] == 0.0, lift = floored[i - c0] != 0.0;
        const double n = lift ? self.n_floor : u[i];
        x[i - c0] =
            lift ? self.x_floor : (self.reuse && plain && n == key[i] ? cached_x[i] : self.g.g0_power(nu[i - c0]));
        key[i] = plain ? n : -1.0;  // a cell cell() takes: its x is not its density's
        cached_x[i] = x[i - c0];
      }
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) {
        const bool lift = floored[i - c0] != 0.0;
        const double n0 = u[i], s = self.n_floor / n0;
        const double n = lift ? self.n_floor : n0;
        const double mx = lift ? u[su + i] * s : u[su + i], my = lift ? u[2 * su + i] * s : u[2 * su + i];
        const double mz = lift ? u[3 * su + i] * s : u[3 * su + i], E = lift ? u[4 * su + i] * s : u[4 * su + i];
        const double inv_n = 1.0 / n;
        const double ux = mx * inv_n, uy = my * inv_n, uz = mz * inv_n;
        const double T = (E - 0.5 * n * (ux * ux + uy * uy + uz * uz)) * ((2.0 / 3.0) * inv_n);
        const CellEos q = self.g.template cell_eos_below_cap_with<C>(n, T, x[i - c0]);
        w[PN * sw + i] = n;
        w[PVX * sw + i] = ux;
        w[PVY * sw + i] = uy;
        w[PVZ * sw + i] = uz;
        w[PT * sw + i] = T;
        w[PP * sw + i] = q.p;
        w[PC * sw + i] = q.c;
        w[PMU * sw + i] = q.mu;
        w[PLAM * sw + i] = q.lambda;
        w[PKAP * sw + i] = q.kappa;
        w[PGAM * sw + i] = q.gamma;
        w[PDUF * sw + i] = q.dufour;
      }
      for (int i = c0; i < c1; ++i) {
        if (special[i - c0] != 0.0) {
          cell(k, j, i, c[0], c[1], c[2], c[3], c[4], c[5]);
        } else if (floored[i - c0] != 0.0) {  // cell()'s counts and U of the density floor
          c[0] += 1.0;
          c[1] += dm[i - c0];
          c[3] += dE[i - c0];
          const double s = self.n_floor / u[i];  // U written back for these cells only
          u[i] = self.n_floor;
          for (int v = 1; v < kNCons; ++v) u[v * su + i] *= s;
        }
      }
    }
#endif
  }

  KOKKOS_FORCEINLINE_FUNCTION void cell(const int k, const int j, const int i, double& nu_cells, double& mass,
                                        double& T_cells, double& energy, double& cap, double& bad) const {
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
    // one division for the four quotients by n (they change at round-off only)
    const double inv_n = 1.0 / n;
    const double ux = U(IMX, k, j, i) * inv_n, uy = U(IMY, k, j, i) * inv_n, uz = U(IMZ, k, j, i) * inv_n;
    const double ekin = 0.5 * n * (ux * ux + uy * uy + uz * uz);
    double T = (E - ekin) * ((2.0 / 3.0) * inv_n);
    if (!(T >= T_floor)) {
      T_cells += 1.0;
      const double Enew = ekin + 1.5 * n * T_floor;
      energy += (Enew - E) * vol;
      T = T_floor;
      U(IEN, k, j, i) = Enew;
    }
    if (g.volume_fraction(n) > g.nu_cap) cap += 1.0;
    const CellEos q = g.template cell_eos_with<C>(n, T);  // p, c, transport, gamma from one g0
    W(PN, k, j, i) = n;
    W(PVX, k, j, i) = ux;
    W(PVY, k, j, i) = uy;
    W(PVZ, k, j, i) = uz;
    W(PT, k, j, i) = T;
    W(PP, k, j, i) = q.p;
    W(PC, k, j, i) = q.c;
    W(PMU, k, j, i) = q.mu;
    W(PLAM, k, j, i) = q.lambda;
    W(PKAP, k, j, i) = q.kappa;
    W(PGAM, k, j, i) = q.gamma;
    W(PDUF, k, j, i) = q.dufour;
  }
};

}  // namespace

FloorReport compute_primitives(const Fields& f, const Granular& g, const FloorConfig& floors, bool reuse_g0) {
  FloorReport r;
  const double n_floor = g.number_density(floors.nu_floor);
  with_closure(g.closure, [&](auto closure) {
    const ConsToPrim<decltype(closure)> kernel{f.U,
                                               f.W,
                                               f.eos_cache,
                                               g,
                                               n_floor,
                                               floors.T_floor,
                                               f.grid.cell_volume(),
                                               reuse_g0,
                                               g.g0_power(g.volume_fraction(n_floor))};
    reduce_each_row("primitives", f.grid.interior(), kernel, r.nu_floor_cells, r.mass_added, r.T_floor_cells,
                    r.energy_added, r.cap_cells, r.bad_cells);
    return 0;
  });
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
          b.i = i;
          b.j = j;
          b.k = k;
          for (int v = 0; v < kNCons; ++v) b.u[v] = U(v, k + gr.gz, j + gr.gy, i + gr.gx);
          return b;
        }
      }
  return b;
}

}  // namespace granhydro
