#include "granhydro/numerics/positivity.hpp"

#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

// Conserved state, physical flux along D and the wave-speed bound |u_D| + c of one cell, from W.
// `flip` reverses u_D: the mirror image of the cell across a wall.
template <int D>
KOKKOS_INLINE_FUNCTION double cell_state(const Array4& W, int k, int j, int i, bool flip, double U[kNCons],
                                         double F[kNCons]) {
  const double n = W(PN, k, j, i), T = W(PT, k, j, i), p = W(PP, k, j, i), c = W(PC, k, j, i);
  double u[3] = {W(PVX, k, j, i), W(PVY, k, j, i), W(PVZ, k, j, i)};
  if (flip) u[D] = -u[D];
  const double E = 0.5 * n * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) + 1.5 * n * T;
  U[IDN] = n;
  U[IMX] = n * u[0];
  U[IMY] = n * u[1];
  U[IMZ] = n * u[2];
  U[IEN] = E;
  F[IDN] = n * u[D];
  F[IMX] = n * u[0] * u[D];
  F[IMY] = n * u[1] * u[D];
  F[IMZ] = n * u[2] * u[D];
  F[IMX + D] += p;
  F[IEN] = (E + p) * u[D];
  return dabs(u[D]) + c;
}

// First-order Rusanov flux on the face with array index (k, j, i) normal to D (the lower face of
// cell (k, j, i)). At a wall face the outside state is the mirror of the inside cell and the flux
// is reduced to the wall pressure (boundary/wall_faces.hpp; docs/numerics.md shows the clipped flux
// keeps the update admissible).
template <int D>
KOKKOS_INLINE_FUNCTION void first_order_flux(const Array4& W, int k, int j, int i, const WallFaces& walls,
                                             double F[kNCons]) {
  double UL[kNCons], FL[kNCons], UR[kNCons], FR[kNCons];
  const bool bottom = D == 2 && k == walls.plate, top = D == 2 && k == walls.ceiling;
  const int ka = D == 2 ? k - 1 : k, ja = D == 1 ? j - 1 : j, ia = D == 0 ? i - 1 : i;  // lower cell
  double SL, SR;
  if (bottom) {
    SR = cell_state<D>(W, k, j, i, false, UR, FR);
    SL = cell_state<D>(W, k, j, i, true, UL, FL);
  } else if (top) {
    SL = cell_state<D>(W, ka, ja, ia, false, UL, FL);
    SR = cell_state<D>(W, ka, ja, ia, true, UR, FR);
  } else {
    SL = cell_state<D>(W, ka, ja, ia, false, UL, FL);
    SR = cell_state<D>(W, k, j, i, false, UR, FR);
  }
  const double S = dmax(SL, SR);
  for (int v = 0; v < kNCons; ++v) F[v] = 0.5 * (FL[v] + FR[v]) - 0.5 * S * (UR[v] - UL[v]);
  if (bottom || top) wall_inviscid_flux(F, F);
}

template <int D>
KOKKOS_INLINE_FUNCTION void add_first_order_divergence(const Array4& W, int k, int j, int i, const WallFaces& walls,
                                                       double inv_d, double acc[kNCons]) {
  double Fl[kNCons], Fu[kNCons];
  first_order_flux<D>(W, k, j, i, walls, Fl);
  first_order_flux<D>(W, k + (D == 2), j + (D == 1), i + (D == 0), walls, Fu);
  for (int v = 0; v < kNCons; ++v) acc[v] -= (Fu[v] - Fl[v]) * inv_d;
}

// For an unflagged cell: the change of its update when the face shared with a neighbour flagged in
// this round switches from the high-order flux (in Fd) to the first-order one.
template <int D>
KOKKOS_INLINE_FUNCTION void add_face_corrections(const Array4& W, const Array4& Fd, const Array4& flag, int k, int j,
                                                 int i, const WallFaces& walls, double round, double inv_d,
                                                 double corr[kNCons], bool& any) {
  const int dk = D == 2, dj = D == 1, di = D == 0;
  double Ff[kNCons];
  // lower face (array index of the cell itself), unless it is a wall face
  if (!(D == 2 && k == walls.plate) && flag(0, k - dk, j - dj, i - di) == round) {
    first_order_flux<D>(W, k, j, i, walls, Ff);
    for (int v = 0; v < kNCons; ++v) corr[v] += (Ff[v] - Fd(v, k, j, i)) * inv_d;
    any = true;
  }
  // upper face
  if (!(D == 2 && k + 1 == walls.ceiling) && flag(0, k + dk, j + dj, i + di) == round) {
    first_order_flux<D>(W, k + dk, j + dj, i + di, walls, Ff);
    for (int v = 0; v < kNCons; ++v) corr[v] -= (Ff[v] - Fd(v, k + dk, j + dj, i + di)) * inv_d;
    any = true;
  }
}

struct FallbackRound {
  Array4 U, U0, W, Fx, Fy, Fz, flag;
  Granular g;
  double dt, a, b, g_eff, round;
  double idx, idy, idz;  // 1/spacing, 0 for an inactive direction
  WallFaces walls;       // the plate's and the ceiling's face (boundary/wall_faces.hpp)
  bool loss;

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i) const {
    const double fl = flag(0, k, j, i);
    if (fl == round) {
      // The whole cell first-order, from the stage's input: U itself for a cell flagged by the
      // update (it was not written), else (corrected in an earlier round) rebuilt from W, which
      // agrees with it to round-off.
      double Ui[kNCons], Fdum[kNCons];
      cell_state<0>(W, k, j, i, false, Ui, Fdum);
      if (round == 1.0)
        for (int v = 0; v < kNCons; ++v) Ui[v] = U(v, k, j, i);
      double acc[kNCons] = {0, 0, 0, 0, 0};
      if (idx != 0.0) add_first_order_divergence<0>(W, k, j, i, walls, idx, acc);
      if (idy != 0.0) add_first_order_divergence<1>(W, k, j, i, walls, idy, acc);
      if (idz != 0.0) add_first_order_divergence<2>(W, k, j, i, walls, idz, acc);
      // A wall face belongs to this cell alone: record the flux it used, so the wall-force
      // diagnostic (the sum over wall faces of Fz) stays the force the state felt.
      if (k == walls.plate || k + 1 == walls.ceiling) {
        double Fw[kNCons];
        const int kf = k == walls.plate ? k : k + 1;
        first_order_flux<2>(W, kf, j, i, walls, Fw);
        for (int v = 0; v < kNCons; ++v) Fz(v, kf, j, i) = Fw[v];
      }
      double u[kNCons];
      for (int v = 0; v < kNCons; ++v) u[v] = Ui[v] + dt * acc[v];
      // Gravity, solved exactly over the step on the transported state: the momentum changes by
      // -n g dt and the energy by the work -g dt (n u_z - n g dt/2), so the internal energy is
      // exactly unchanged (an explicit source would remove n g^2 dt^2 / 2 of it).
      const double n = u[IDN];
      u[IEN] -= dt * g_eff * (u[IMZ] - 0.5 * dt * g_eff * n);
      u[IMZ] -= dt * g_eff * n;
      if (loss && n > 0.0) {
        // Collisional cooling at fixed n and u, exactly: dT/dt = -r T^{3/2} with
        // r = (2/(3n)) gamma(n, 1), so T(dt) = T / (1 + r sqrt(T) dt / 2)^2 > 0.
        const double ekin = 0.5 * (u[IMX] * u[IMX] + u[IMY] * u[IMY] + u[IMZ] * u[IMZ]) / n;
        const double T = (u[IEN] - ekin) / (1.5 * n);
        if (T > 0.0) {
          const double r = (2.0 / (3.0 * n)) * g.collisional_loss(n, 1.0);
          const double s = 1.0 + 0.5 * r * kmath::sqrt(T) * dt;
          u[IEN] = ekin + 1.5 * n * T / (s * s);
        }
      }
      for (int v = 0; v < kNCons; ++v) U(v, k, j, i) = a == 0.0 ? u[v] : a * U0(v, k, j, i) + b * u[v];
    } else if (fl == 0.0) {
      double corr[kNCons] = {0, 0, 0, 0, 0};
      bool any = false;
      if (idx != 0.0) add_face_corrections<0>(W, Fx, flag, k, j, i, walls, round, idx, corr, any);
      if (idy != 0.0) add_face_corrections<1>(W, Fy, flag, k, j, i, walls, round, idy, corr, any);
      if (idz != 0.0) add_face_corrections<2>(W, Fz, flag, k, j, i, walls, round, idz, corr, any);
      if (any)
        for (int v = 0; v < kNCons; ++v) U(v, k, j, i) += b * dt * corr[v];
    }
  }
};

// After a round: flag the unflagged cells the corrections made inadmissible (for the next round),
// and count the cells of this round still inadmissible after their first-order update.
struct MarkRound {
  Array4 U, flag;
  double round;
  bool count_unresolved;

  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& sum) const {
    const double fl = flag(0, k, j, i);
    if (fl != 0.0 && fl != round) return;
    double u[kNCons];
    for (int v = 0; v < kNCons; ++v) u[v] = U(v, k, j, i);
    if (admissible(u)) return;
    if (fl == 0.0) {
      if (!count_unresolved) {
        flag(0, k, j, i) = round + 1.0;
        sum += 1.0;
      }
    } else if (count_unresolved) {
      sum += 1.0;
    }
  }
};

}  // namespace

FallbackReport positivity_fallback(const Fields& f, const HaloExchange& halo, const FallbackParams& p, double flagged,
                                   const Communicator& comm) {
  const Grid& gr = f.grid;
  FallbackReport r;
  const Box box = gr.interior();
  const WallFaces walls = WallFaces::of(gr, p.z_walls);
  constexpr int kMaxRounds = 64;  // a flagged cell's neighbours rarely cascade beyond 2-3 rounds
  double round = 1.0;
  while (flagged > 0.0) {
    if (r.rounds == kMaxRounds) {
      r.unresolved += flagged;
      break;
    }
    halo.exchange(f.flag);
    r.cells += flagged;
    ++r.rounds;
    const FallbackRound fallback{f.U,
                                 f.U0,
                                 f.W,
                                 f.F[0],
                                 f.F[1],
                                 f.F[2],
                                 f.flag,
                                 p.granular,
                                 p.dt,
                                 p.a,
                                 p.b,
                                 p.g_eff,
                                 round,
                                 gr.active(0) ? 1.0 / gr.dx : 0.0,
                                 gr.active(1) ? 1.0 / gr.dy : 0.0,
                                 gr.active(2) ? 1.0 / gr.dz : 0.0,
                                 walls,
                                 p.collisional_loss};
    for_each_cell("positivity_fallback", box, fallback);
    double counts[2] = {sum_each_cell("positivity_unresolved", box, MarkRound{f.U, f.flag, round, true}),
                        sum_each_cell("positivity_mark", box, MarkRound{f.U, f.flag, round, false})};
    comm.sum(counts, 2);
    r.unresolved += counts[0];
    flagged = counts[1];
    round += 1.0;
  }
  return r;
}

}  // namespace granhydro
