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
  bool reuse;  // take x from the cache where n is the cached one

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
  // vectorise: (1) flag the cells that need a floor, are bad or lie past the cap; (2) the pow of
  // g0 for every cell (a library call, scalar), or with reuse the cached one where n is the cached
  // n, and the cache updated; (3) primitives and cell_eos_below_cap from it,
  // vectorised; (4) the flagged cells again through cell(), which applies floors and counts.
  // (3) gives bit for bit what cell() gives for the cells it keeps.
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
      double nu[kChunk], x[kChunk], special[kChunk];
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) {
        const double n = u[i], mx = u[su + i], my = u[2 * su + i], mz = u[3 * su + i], E = u[4 * su + i];
        // x - x == 0 exactly when x is finite (is_finite without its &&), and & rather than &&:
        // no branches, so the loop stays vectorisable
        const bool finite = (n - n == 0.0) & (mx - mx == 0.0) & (my - my == 0.0) & (mz - mz == 0.0) & (E - E == 0.0);
        const double inv_n = 1.0 / n;
        const double ux = mx * inv_n, uy = my * inv_n, uz = mz * inv_n;
        const double T = (E - 0.5 * n * (ux * ux + uy * uy + uz * uz)) * ((2.0 / 3.0) * inv_n);
        const double v = self.g.volume_fraction(n);
        const bool plain = finite & (n > 0.0) & !(n < self.n_floor) & (T >= self.T_floor) & !(v > self.g.nu_cap);
        special[i - c0] = plain ? 0.0 : 1.0;
        nu[i - c0] = plain ? v : 0.5 * self.g.nu_cap;  // a harmless argument for the pow
      }
      for (int i = c0; i < c1; ++i) {
        const bool plain = special[i - c0] == 0.0;
        x[i - c0] = self.reuse && plain && u[i] == key[i] ? cached_x[i] : self.g.g0_power(nu[i - c0]);
        key[i] = plain ? u[i] : -1.0;  // a floored cell's x is not its density's
        cached_x[i] = x[i - c0];
      }
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) {
        const double n = u[i];
        const double inv_n = 1.0 / n;
        const double ux = u[su + i] * inv_n, uy = u[2 * su + i] * inv_n, uz = u[3 * su + i] * inv_n;
        const double T = (u[4 * su + i] - 0.5 * n * (ux * ux + uy * uy + uz * uz)) * ((2.0 / 3.0) * inv_n);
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
      for (int i = c0; i < c1; ++i)
        if (special[i - c0] != 0.0) cell(k, j, i, c[0], c[1], c[2], c[3], c[4], c[5]);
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
  with_closure(g.closure, [&](auto closure) {
    const ConsToPrim<decltype(closure)> kernel{
        f.U, f.W, f.eos_cache, g, g.number_density(floors.nu_floor), floors.T_floor, f.grid.cell_volume(), reuse_g0};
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
