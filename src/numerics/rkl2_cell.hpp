#pragma once
// One cell of an RKL2 stage (numerics/super_time_step.hpp), given its rates M(Y_{j-1}): shared by
// the stage that reads the face fluxes from Fields::F (super_time_step.cpp) and the fused one that
// computes them itself (parabolic_stage.cpp), so that the two give the same bits.
#include "granhydro/mesh/fields.hpp"
#include "granhydro/mesh/row_pointers.hpp"
#include "granhydro/numerics/positivity.hpp"
#include "granhydro/numerics/super_time_step.hpp"

namespace granhydro {

// W of a cell whose T changed at fixed n (so fixed g0): p scales with T, c, mu, lambda and kappa
// with sqrt(T), gamma and the density-gradient heat-flux coefficient with T^{3/2}. No EOS
// evaluation. Within the RKL2 stages (FreezeDufour) PDUF keeps the value of the half step's start:
// -dufour grad n is then a fixed flux of that half step (n is fixed too), a source the parabolic
// operator is stepped around, not a part of it (super_time_step.hpp).
// On the raw offsets (mesh/row_pointers.hpp): variable v of the cell at o is W[v*sv + o]; from Win
// into Wout (the same array, or the next stage's: every variable is read before any is written).
template <bool FreezeDufour>
KOKKOS_FORCEINLINE_FUNCTION void rescale_to_temperature(const double* Win, double* Wout, long sv, long o, double T) {
  const double ratio = T / Win[PT * sv + o], root = kmath::sqrt(ratio);
  const double p = Win[PP * sv + o], c = Win[PC * sv + o], mu = Win[PMU * sv + o], lam = Win[PLAM * sv + o];
  const double kap = Win[PKAP * sv + o], gam = Win[PGAM * sv + o], duf = Win[PDUF * sv + o];
  Wout[PT * sv + o] = T;
  Wout[PP * sv + o] = p * ratio;
  Wout[PC * sv + o] = c * root;
  Wout[PMU * sv + o] = mu * root;
  Wout[PLAM * sv + o] = lam * root;
  Wout[PKAP * sv + o] = kap * root;
  Wout[PGAM * sv + o] = gam * (ratio * root);
  if constexpr (!FreezeDufour) Wout[PDUF * sv + o] = duf * (ratio * root);
}

template <bool FreezeDufour>
KOKKOS_FORCEINLINE_FUNCTION void rescale_to_temperature(double* W, long sv, long o, double T) {
  rescale_to_temperature<FreezeDufour>(W, W, sv, o, T);
}

// Branch-free per cell (selects instead of early returns, every variable written out). First:
// stage 1, which also stores M(Y_0). W(Y_j) goes into Wout: W itself, rescaled in place (the split
// stage), or an array of its own (the fused stage, whose neighbours still read W(Y_{j-1})). The
// variables the stages keep (n, dufour) are not written: in an array of its own,
// rkl2_begin_primitives has put them there for the half step.
template <bool First>
struct Rkl2Cell {
  const double *U, *Y0, *Yp_in;  // Y_{j-1}, Y_0, Y_{j-2}
  double *Yp, *M0;               // Yp: where Y_j goes (Yp_in from stage 3 on)
  const double* Win;             // W(Y_{j-1})
  double* Wout;                  // W(Y_j): Win itself, or W_next
  long sv;
  double tau, mu, nu, mu_tilde, gamma_tilde;
  double T_floor, vol;

  KOKKOS_FORCEINLINE_FUNCTION double stage(int v, long o, double m) const {
    const long a = v * sv + o;
    if constexpr (First) {
      M0[a] = m;
      return U[a] + mu_tilde * tau * m;
    } else {
      return mu * U[a] + nu * Yp_in[a] + (1.0 - mu - nu) * Y0[a] + tau * (mu_tilde * m + gamma_tilde * M0[a]);
    }
  }

  // The cell at offset o with its rates M(Y_{j-1}) of momentum and energy (m[IMX..IEN]; there is
  // no mass flux in the parabolic part); what it adds to the three sums is returned, not added, so
  // that a row can sum them in order after its vectorised loop.
  KOKKOS_FORCEINLINE_FUNCTION void update(long o, const double (&m)[kNCons], double& flagged, double& T_cell,
                                          double& energy) const {
    const double n = U[IDN * sv + o];
    const double mx = stage(IMX, o, m[IMX]), my = stage(IMY, o, m[IMY]), mz = stage(IMZ, o, m[IMZ]);
    double E = stage(IEN, o, m[IEN]);
    // A non-finite candidate is not written (the driver retakes the step). n > 0 is unchanged.
    const double inv_n = 1.0 / n;
    const double ux = mx * inv_n, uy = my * inv_n, uz = mz * inv_n;
    const double ekin = 0.5 * n * (ux * ux + uy * uy + uz * uz);
    const double eint = E - ekin;
    const bool ok = is_finite(eint) && is_finite(ekin);
    flagged = ok ? 0.0 : 1.0;
    // The temperature floor, counted: it also catches an internal energy <= 0, which a cell near
    // T = 0 can reach at any dt (the stress work through its faces and the change of its own
    // kinetic energy balance only to O(dt)); retaking the step would not help there.
    const double T_raw = eint * (2.0 / 3.0) * inv_n;
    const bool floor = ok && !(T_raw >= T_floor);
    const double E_floor = ekin + 1.5 * n * T_floor;
    T_cell = floor ? 1.0 : 0.0;
    energy = floor ? (E_floor - E) * vol : 0.0;
    E = floor ? E_floor : E;
    const double T = floor ? T_floor : T_raw;
    // Y_j is written over Y_{j-2} (Fields::Y_prev), which no later stage needs; the caller then
    // swaps the two arrays' roles (rkl2_rotate), so no copy of Y_{j-1} is made.
    Yp[IDN * sv + o] = n;
    Yp[IMX * sv + o] = ok ? mx : U[IMX * sv + o];
    Yp[IMY * sv + o] = ok ? my : U[IMY * sv + o];
    Yp[IMZ * sv + o] = ok ? mz : U[IMZ * sv + o];
    Yp[IEN * sv + o] = ok ? E : U[IEN * sv + o];
    // The primitives of Y_j without an EOS evaluation: n is unchanged, so g0 is too.
    const double wx = Win[PVX * sv + o], wy = Win[PVY * sv + o], wz = Win[PVZ * sv + o];
    Wout[PVX * sv + o] = ok ? ux : wx;
    Wout[PVY * sv + o] = ok ? uy : wy;
    Wout[PVZ * sv + o] = ok ? uz : wz;
    rescale_to_temperature<true>(Win, Wout, sv, o, ok ? T : Win[PT * sv + o]);
  }
};

// Stage j's cell on f's arrays (where each Y comes from: super_time_step.hpp), W(Y_j) into Wout.
template <bool First>
Rkl2Cell<First> rkl2_cell(const Fields& f, int j, const Rkl2Coefficients& c, double tau, double T_floor,
                          const Array4& Wout) {
  // Y_0 is in U0 (rkl2_begin): stage 1 reads Y_{j-1} = Y_0 there, stage 2 Y_{j-2} = Y_0.
  return {First ? f.U0.data() : f.U.data(),
          f.U0.data(),
          j == 2 ? f.U0.data() : f.Y_prev.data(),
          f.Y_prev.data(),
          f.M0.data(),
          f.W.data(),
          Wout.data(),
          long(f.U.stride(0)),
          tau,
          c.mu,
          c.nu,
          c.mu_tilde,
          c.gamma_tilde,
          T_floor,
          f.grid.cell_volume()};
}

}  // namespace granhydro
