#pragma once
// The kernels as they were before the row-pointer rewrite of issue 21 (commit c881c3f:
// src/numerics/viscous_flux.cpp, super_time_step.cpp, update.cpp, timestep.cpp): View-indexed, one
// cell at a time, with runtime branches for the inactive directions. Kept as the reference the
// vectorised kernels must match bit for bit (test_row_kernels.cpp); not used by the solver. The
// primitives' cell-by-cell form, likewise, for the host rows that floor the density themselves.
#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/numerics/positivity.hpp"
#include "granhydro/numerics/stencil.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {
namespace reference {

template <int D, bool DensityHeat>
struct ViscousFlux {
  Array4 W, F;
  Box faces;
  double inv_dx[3];    // 1/spacing, 0 for an inactive direction
  InelasticWall sink;  // the inelastic wall's energy sink (off: adiabatic)
  WallFaces walls;     // the plate's and the ceiling's face (boundary/wall_faces.hpp)
  Granular g;
  bool add;   // onto the inviscid flux (unsplit), or the whole flux (parabolic sub-step)
  bool pull;  // walls.viscous_pull: skip the wall's only-pushes rule (sensitivity tests only)

  KOKKOS_INLINE_FUNCTION double grad(int v, int k, int j, int i, int t) const {
    // d W(v)/dx_t at the face
    if (t == D) return (W(v, k, j, i) - at<D>(W, v, k, j, i, -1)) * inv_dx[D];
    if (inv_dx[t] == 0.0) return 0.0;
    const int di = t == 0, dj = t == 1, dk = t == 2;
    const int ai = i - (D == 0), aj = j - (D == 1), ak = k - (D == 2);  // cell a
    const double db = W(v, k + dk, j + dj, i + di) - W(v, k - dk, j - dj, i - di);
    const double da = W(v, ak + dk, aj + dj, ai + di) - W(v, ak - dk, aj - dj, ai - di);
    return 0.25 * (da + db) * inv_dx[t];
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    const double mu = 0.5 * (W(PMU, k, j, i) + at<D>(W, PMU, k, j, i, -1));
    const double lam = 0.5 * (W(PLAM, k, j, i) + at<D>(W, PLAM, k, j, i, -1));
    const double kap = 0.5 * (W(PKAP, k, j, i) + at<D>(W, PKAP, k, j, i, -1));
    double du[3][3];  // du[m][t] = d u_m / d x_t
    for (int m = 0; m < 3; ++m)
      for (int t = 0; t < 3; ++t) du[m][t] = grad(PVX + m, k, j, i, t);
    const double div = du[0][0] + du[1][1] + du[2][2];
    double energy = 0.0;
    const bool wall = D == 2 && walls.at(k);
    // A parabolic sub-step finds the inviscid wall flux of its state at the wall faces
    // (inviscid_wall_flux): the bound of the wall rule below. Everything else starts from zero.
    const double inviscid_wall = !add && wall ? F(IMZ, k, j, i) : 0.0;
    if (!add) {
      for (int v = 0; v < kNCons; ++v) F(v, k, j, i) = 0.0;
    }
    for (int m = 0; m < 3; ++m) {
      double tau = mu * (du[D][m] + du[m][D]);
      if (m == D) tau += (lam - (2.0 / 3.0) * mu) * div;
      const double u_face = 0.5 * (W(PVX + m, k, j, i) + at<D>(W, PVX + m, k, j, i, -1));
      F(IMX + m, k, j, i) -= tau;
      energy -= tau * u_face;
    }
    double q = -kap * grad(PT, k, j, i, D);
    if constexpr (DensityHeat) {
      // An adiabatic wall carries no heat at all, the density-gradient part included (the mirrored
      // ghosts make grad n zero there already; written out, as the stress work below).
      // The face coefficient is the harmonic mean of the two cells' (second order where smooth, as
      // the arithmetic one): at the edge of a layer dufour ~ T^{3/2} is largest in the near-empty
      // cell, and an arithmetic mean lets the energy it receives raise its own coefficient
      // (runaway heating of a cell with no heat capacity); the harmonic mean stays below twice
      // the smaller of the two (docs/numerics.md).
      const double da = at<D>(W, PDUF, k, j, i, -1), db = W(PDUF, k, j, i);
      const double duf = da + db > 0.0 ? 2.0 * da * db / (da + db) : 0.0;
      if (!wall) q -= duf * grad(PN, k, j, i, D);
    }
    if (wall) {
      // The wall only pushes and does no work (boundary/wall_faces.hpp): the total normal momentum
      // flux (the inviscid wall pressure plus the viscous normal stress -(lambda + 4mu/3) du_z/dz)
      // is clipped at >= 0, and no stress-work flux goes through it (the mirrored ghosts make it
      // zero already; written out so the clip cannot change it).
      if (!pull) F(IMZ, k, j, i) = wall_viscous_normal_flux(inviscid_wall, F(IMZ, k, j, i));
      energy = 0.0;
      if (sink.on) {
        const int kin = k == walls.plate ? k : k - 1;
        const double out = sink.energy_flux(g, W(PN, kin, j, i), W(PT, kin, j, i));
        q = k == walls.plate ? -out : out;
      }
    }
    F(IEN, k, j, i) += energy + q;
  }
};

template <bool FreezeDufour>
KOKKOS_INLINE_FUNCTION void rescale_to_temperature(const Array4& W, int k, int j, int i, double T) {
  const double ratio = T / W(PT, k, j, i), root = kmath::sqrt(ratio);
  W(PT, k, j, i) = T;
  W(PP, k, j, i) *= ratio;
  W(PC, k, j, i) *= root;
  W(PMU, k, j, i) *= root;
  W(PLAM, k, j, i) *= root;
  W(PKAP, k, j, i) *= root;
  W(PGAM, k, j, i) *= ratio * root;
  if constexpr (!FreezeDufour) W(PDUF, k, j, i) *= ratio * root;
}

template <bool First>
struct Rkl2Stage {
  Array4 U, Y0, Yp, M0, Fx, Fy, Fz, W;
  double inv_dx, inv_dy, inv_dz;  // 1/spacing, 0 for an inactive direction
  double tau, mu, nu, mu_tilde, gamma_tilde;
  double T_floor, vol;

  // -div F of variable v: M(Y_{j-1}); there is no mass flux in the parabolic part.
  KOKKOS_INLINE_FUNCTION double rate(int v, int k, int j, int i) const {
    double d = 0.0;
    if (inv_dx != 0.0) d += (Fx(v, k, j, i + 1) - Fx(v, k, j, i)) * inv_dx;
    if (inv_dy != 0.0) d += (Fy(v, k, j + 1, i) - Fy(v, k, j, i)) * inv_dy;
    if (inv_dz != 0.0) d += (Fz(v, k + 1, j, i) - Fz(v, k, j, i)) * inv_dz;
    return -d;
  }
  KOKKOS_INLINE_FUNCTION double stage(int v, int k, int j, int i, double m) const {
    if constexpr (First) {
      M0(v, k, j, i) = m;
      return U(v, k, j, i) + mu_tilde * tau * m;
    } else {
      return mu * U(v, k, j, i) + nu * Yp(v, k, j, i) + (1.0 - mu - nu) * Y0(v, k, j, i) +
             tau * (mu_tilde * m + gamma_tilde * M0(v, k, j, i));
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& flagged, double& T_cells, double& energy) const {
    const double n = U(IDN, k, j, i);
    const double mx = stage(IMX, k, j, i, rate(IMX, k, j, i)), my = stage(IMY, k, j, i, rate(IMY, k, j, i)),
                 mz = stage(IMZ, k, j, i, rate(IMZ, k, j, i));
    double E = stage(IEN, k, j, i, rate(IEN, k, j, i));
    // A non-finite candidate is not written (the driver retakes the step). n > 0 is unchanged.
    const double inv_n = 1.0 / n;
    const double ux = mx * inv_n, uy = my * inv_n, uz = mz * inv_n;
    const double ekin = 0.5 * n * (ux * ux + uy * uy + uz * uz);
    const double eint = E - ekin;
    const bool ok = is_finite(eint) && is_finite(ekin);
    flagged += ok ? 0.0 : 1.0;
    // The temperature floor, counted: it also catches an internal energy <= 0, which a cell near
    // T = 0 can reach at any dt (the stress work through its faces and the change of its own
    // kinetic energy balance only to O(dt)); retaking the step would not help there.
    const double T_raw = eint * (2.0 / 3.0) * inv_n;
    const bool floor = ok && !(T_raw >= T_floor);
    const double E_floor = ekin + 1.5 * n * T_floor;
    T_cells += floor ? 1.0 : 0.0;
    energy += floor ? (E_floor - E) * vol : 0.0;
    E = floor ? E_floor : E;
    const double T = floor ? T_floor : T_raw;
    // Y_j is written over Y_{j-2} (Fields::Y_prev), which no later stage needs; the caller then
    // swaps the two arrays' roles (rkl2_rotate), so no copy of Y_{j-1} is made.
    Yp(IDN, k, j, i) = n;
    Yp(IMX, k, j, i) = ok ? mx : U(IMX, k, j, i);
    Yp(IMY, k, j, i) = ok ? my : U(IMY, k, j, i);
    Yp(IMZ, k, j, i) = ok ? mz : U(IMZ, k, j, i);
    Yp(IEN, k, j, i) = ok ? E : U(IEN, k, j, i);
    // The primitives of Y_j without an EOS evaluation: n is unchanged, so g0 is too.
    W(PVX, k, j, i) = ok ? ux : W(PVX, k, j, i);
    W(PVY, k, j, i) = ok ? uy : W(PVY, k, j, i);
    W(PVZ, k, j, i) = ok ? uz : W(PVZ, k, j, i);
    rescale_to_temperature<true>(W, k, j, i, ok ? T : W(PT, k, j, i));
  }
};

struct UpdateStage {
  Array4 U, U0, W, Fx, Fy, Fz, flag;
  Box box;
  double dt, a, b, g_eff;
  double idx, idy, idz;  // 1/spacing, 0 for an inactive direction
  bool loss, centred_work;

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& flagged) const {
    double div[kNCons] = {0, 0, 0, 0, 0};
    if (idx != 0.0)
      for (int v = 0; v < kNCons; ++v) div[v] += (Fx(v, k, j, i + 1) - Fx(v, k, j, i)) * idx;
    if (idy != 0.0)
      for (int v = 0; v < kNCons; ++v) div[v] += (Fy(v, k, j + 1, i) - Fy(v, k, j, i)) * idy;
    if (idz != 0.0)
      for (int v = 0; v < kNCons; ++v) div[v] += (Fz(v, k + 1, j, i) - Fz(v, k, j, i)) * idz;
    const double n = W(PN, k, j, i);
    double S[kNCons] = {0, 0, 0, 0, 0};
    S[IMZ] = -n * g_eff;
    // The work -g m_z with the start-of-stage m_z (Heun's stages average it exactly), or with the
    // time-centred (m_z + m_z^new)/2 (forward Euler; numerics/update.hpp says why).
    const double mz = U(IMZ, k, j, i);
    const double mz_work = centred_work ? mz + 0.5 * dt * (S[IMZ] - div[IMZ]) : mz;
    S[IEN] = -mz_work * g_eff - (loss ? W(PGAM, k, j, i) : 0.0);
    double u[kNCons];
    for (int v = 0; v < kNCons; ++v) {
      const double stage = U(v, k, j, i) + dt * (S[v] - div[v]);
      u[v] = a == 0.0 ? stage : a * U0(v, k, j, i) + b * stage;
    }
    // Only an admissible candidate is written; the others keep their input and are flagged for
    // the first-order fallback (numerics/positivity).
    const bool ok = admissible(u);
    if (ok)
      for (int v = 0; v < kNCons; ++v) U(v, k, j, i) = u[v];
    flag(0, k, j, i) = ok ? 0.0 : 1.0;
    flagged += ok ? 0.0 : 1.0;
  }
};

struct Limits {
  Array4 W;
  double idx, idy, idz, sum_idx2;
  bool transport, loss, faces;

  // sum over the active directions of (c(-1/2) + c(+1/2)) / dx_d^2, with c at a face the mean of
  // its two cells (what the flux kernels use): twice the diagonal of the discrete diffusion
  // operator, by Gershgorin also a bound on its spectral radius up to a factor 2.
  KOKKOS_INLINE_FUNCTION double face_sum(int v, int k, int j, int i) const {
    const double c = W(v, k, j, i);
    double s = 0.0;
    if (idx != 0.0) s += (c + 0.5 * (W(v, k, j, i - 1) + W(v, k, j, i + 1))) * idx * idx;
    if (idy != 0.0) s += (c + 0.5 * (W(v, k, j - 1, i) + W(v, k, j + 1, i))) * idy * idy;
    if (idz != 0.0) s += (c + 0.5 * (W(v, k - 1, j, i) + W(v, k + 1, j, i))) * idz * idz;
    return s;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& ac, double& vis, double& th, double& co,
                                         double& rx, double& ry, double& rz) const {
    const double n = W(PN, k, j, i), c = W(PC, k, j, i), T = W(PT, k, j, i);
    const double ax = (dabs(W(PVX, k, j, i)) + c) * idx, ay = (dabs(W(PVY, k, j, i)) + c) * idy,
                 az = (dabs(W(PVZ, k, j, i)) + c) * idz;
    ac = dmin(ac, 1.0 / (ax + ay + az));
    rx = dmax(rx, ax);
    ry = dmax(ry, ay);
    rz = dmax(rz, az);
    if (transport && faces) {
      // Forward Euler is stable for dt <= 1 / diagonal: 1/(2 D sum 1/dx^2) on a uniform state.
      const double dv = (4.0 / 3.0) * face_sum(PMU, k, j, i) + face_sum(PLAM, k, j, i);
      vis = dmin(vis, n / dv);
      th = dmin(th, 1.5 * n / face_sum(PKAP, k, j, i));
    } else if (transport) {
      const double Dv = ((4.0 / 3.0) * W(PMU, k, j, i) + W(PLAM, k, j, i)) / n;
      const double Dt = 2.0 * W(PKAP, k, j, i) / (3.0 * n);
      vis = dmin(vis, 1.0 / (2.0 * Dv * sum_idx2));
      th = dmin(th, 1.0 / (2.0 * Dt * sum_idx2));
    }
    if (loss && !faces) {
      const double gam = W(PGAM, k, j, i);
      if (gam > 0.0) co = dmin(co, 1.5 * n * T / gam);
    }
  }
};

struct Cooling {
  Array4 U, W;
  double tau, T_floor, vol;

  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& T_cells, double& energy, double&) const {
    // r sqrt(T) tau / 2 = (2/(3n)) gamma(n, 1) sqrt(T) tau / 2 = gamma(n, T) tau / (3 n T); W is
    // the cell's (T >= T_floor > 0)
    const double n = W(PN, k, j, i), T = W(PT, k, j, i), gam = W(PGAM, k, j, i);
    const double s = 1.0 + gam * tau / (3.0 * n * T);
    const double T_cool = T / (s * s);
    const bool floor = !(T_cool >= T_floor);
    const double T_new = floor ? T_floor : T_cool;
    T_cells += floor ? 1.0 : 0.0;
    energy += floor ? 1.5 * n * (T_floor - T_cool) * vol : 0.0;
    U(IEN, k, j, i) += 1.5 * n * (T_new - T);
    rescale_to_temperature<false>(W, k, j, i, T_new);
  }
};

// The primitives cell by cell (src/numerics/primitives.cpp's cell(), which its device path and the
// cells its host rows set aside still run), with the floors applied and counted there: the
// reference for the host rows, which take the density-floored cells in their vectorised loops.
template <class C>
struct ConsToPrim {
  Array4 U, W;
  Granular g;
  double n_floor, T_floor, vol;

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& nu_cells, double& mass,
                                         double& T_cells, double& energy, double& cap, double& bad) const {
    double n = U(IDN, k, j, i);
    const double mx = U(IMX, k, j, i), my = U(IMY, k, j, i), mz = U(IMZ, k, j, i);
    double E = U(IEN, k, j, i);
    if (!(n > 0.0) || !is_finite(n) || !is_finite(mx) || !is_finite(my) || !is_finite(mz) || !is_finite(E)) {
      bad += 1.0;
      n = n_floor;
      E = 1.5 * n * T_floor;
    }
    if (n < n_floor) {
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
    const CellEos q = g.template cell_eos_with<C>(n, T);
    const double w[kNPrim] = {n, ux, uy, uz, T, q.p, q.c, q.mu, q.lambda, q.kappa, q.gamma, q.dufour};
    for (int v = 0; v < kNPrim; ++v) W(v, k, j, i) = w[v];
  }
};

}  // namespace reference
}  // namespace granhydro
