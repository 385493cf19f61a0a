#include "granhydro/numerics/super_time_step.hpp"

#include <cmath>
#include <utility>

#include "granhydro/mesh/loops.hpp"
#include "granhydro/mesh/row_pointers.hpp"
#include "granhydro/numerics/positivity.hpp"
#include "rkl2_cell.hpp"

namespace granhydro {

int rkl2_stages(double ratio) {
  // (s^2 + s - 2)/4 >= ratio  <=>  s >= sqrt(9/4 + 4 ratio) - 1/2
  int s = int(std::ceil(std::sqrt(2.25 + 4.0 * std::fmax(ratio, 0.0)) - 0.5 - 1e-12));
  if (s < 2) s = 2;
  while (rkl2_reach(s) < ratio) ++s;  // round-off in the square root
  return s;
}

double rkl2_reach(int s) { return 0.25 * (double(s) * s + s - 2.0); }

namespace {
// b_j = (j^2 + j - 2) / (2 j (j + 1)) for j >= 2, b_0 = b_1 = 1/3 (Meyer et al. 2014, eq. 16).
double b(int j) { return j < 2 ? 1.0 / 3.0 : (double(j) * j + j - 2.0) / (2.0 * j * (j + 1.0)); }
}  // namespace

Rkl2Coefficients rkl2_coefficients(int s, int j) {
  const double w1 = 4.0 / (double(s) * s + s - 2.0);
  Rkl2Coefficients c;
  if (j == 1) {
    c.mu_tilde = b(1) * w1;
    return c;
  }
  c.mu = (2.0 * j - 1.0) / j * b(j) / b(j - 1);
  c.nu = -(j - 1.0) / j * b(j) / b(j - 2);
  c.mu_tilde = c.mu * w1;
  c.gamma_tilde = -(1.0 - b(j - 1)) * c.mu_tilde;  // -a_{j-1} mu~_j, a_j = 1 - b_j
  return c;
}

double rkl2_survival(int s, int j) {
  if (j == 0) return 1.0;           // Y_0 enters every stage with total weight 1
  double before = 0.0, last = 1.0;  // the change in Y_{j-1} and Y_j
  for (int k = j + 1; k <= s; ++k) {
    const Rkl2Coefficients c = rkl2_coefficients(s, k);
    const double next = c.mu * last + c.nu * before;
    before = last;
    last = next;
  }
  return last;
}

void Rkl2Combination::add(int j, double w) {
  const Rkl2Coefficients c = rkl2_coefficients(s_, j);
  if (j == 1) {
    w0_ = w;
    before_last_ = 0.0;
    last_ = c.mu_tilde * w;
    return;
  }
  const double next = c.mu * last_ + c.nu * before_last_ + c.mu_tilde * w + c.gamma_tilde * w0_;
  before_last_ = last_;
  last_ = next;
}

namespace {

// The stage that reads M(Y_{j-1}) from the face fluxes in F (viscous_flux); the cell itself is
// rkl2_cell.hpp's. On the raw offsets of mesh/row_pointers.hpp so that a host row vectorises;
// Active: the active directions (mesh/row_pointers.hpp), so that the divergence has no branch.
template <bool First, int Active>
struct Rkl2Stage {
  Rkl2Cell<First> cell;
  const double *Fx, *Fy, *Fz;
  Strides st;
  double inv_dx, inv_dy, inv_dz;  // 1/spacing (of the active directions)

  // -div F of variable v: M(Y_{j-1}); there is no mass flux in the parabolic part.
  KOKKOS_FORCEINLINE_FUNCTION double rate(int v, long o) const {
    const long a = v * st.sv + o;
    double d = 0.0;
    if constexpr ((Active & 1) != 0) d += (Fx[a + 1] - Fx[a]) * inv_dx;
    if constexpr ((Active & 2) != 0) d += (Fy[a + st.sj] - Fy[a]) * inv_dy;
    if constexpr ((Active & 4) != 0) d += (Fz[a + st.sk] - Fz[a]) * inv_dz;
    return -d;
  }
  KOKKOS_FORCEINLINE_FUNCTION void update(long o, double& flagged, double& T_cell, double& energy) const {
    const double m[kNCons] = {0.0, rate(IMX, o), rate(IMY, o), rate(IMZ, o), rate(IEN, o)};
    cell.update(o, m, flagged, T_cell, energy);
  }

  // Device backends: one cell per thread.
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& flagged, double& T_cells, double& energy) const {
    double a, b, c;
    update(st.cell(k, j, i), a, b, c);
    flagged += a;
    T_cells += b;
    energy += c;
  }

  // Host backends: a row in chunks, each a vectorised loop over its cells and then the sums in
  // the cells' order (the same sums, bit for bit, as one cell at a time).
  KOKKOS_INLINE_FUNCTION void row(int k, int j, int i0, int i1, double& flagged, double& T_cells,
                                  double& energy) const {
    const Rkl2Stage self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long o0 = st.cell(k, j, 0);
    constexpr int kChunk = 64;
    double sa = 0, sb = 0, sc = 0;
    for (int c0 = i0; c0 < i1; c0 += kChunk) {
      const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
      double a[kChunk], b[kChunk], c[kChunk];
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) self.update(o0 + i, a[i - c0], b[i - c0], c[i - c0]);
      for (int i = 0; i < c1 - c0; ++i) {
        sa += a[i];
        sb += b[i];
        sc += c[i];
      }
    }
    flagged += sa;
    T_cells += sb;
    energy += sc;
  }
};

// reduce(box, stage): the launch, its sums returned or left in a View.
template <bool First, int Active, class Reduce>
void launch_stage(const Fields& f, int j, const Rkl2Coefficients& c, double tau, double T_floor, const Reduce& reduce) {
  const Grid& gr = f.grid;
  const double* none = nullptr;
  const Rkl2Stage<First, Active> stage{rkl2_cell<First>(f, j, c, tau, T_floor, f.W),
                                       gr.active(0) ? f.F[0].data() : none,
                                       gr.active(1) ? f.F[1].data() : none,
                                       gr.active(2) ? f.F[2].data() : none,
                                       Strides::of(f.U),
                                       gr.active(0) ? 1.0 / gr.dx : 0.0,
                                       gr.active(1) ? 1.0 / gr.dy : 0.0,
                                       gr.active(2) ? 1.0 / gr.dz : 0.0};
  reduce(gr.interior(), stage);
}

template <class Reduce>
void launch_stage(const Fields& f, int s, int j, double tau, double T_floor, const Reduce& reduce) {
  const Rkl2Coefficients c = rkl2_coefficients(s, j);
  with_active_mask(f.grid, [&](auto mask) {
    constexpr int active = decltype(mask)::value;
    if (j == 1)
      launch_stage<true, active>(f, j, c, tau, T_floor, reduce);
    else
      launch_stage<false, active>(f, j, c, tau, T_floor, reduce);
  });
}

}  // namespace

// A named namespace, not the anonymous one: a CUDA build never calls Cooling::row(), and nvcc warns
// about an unreferenced member of a class with internal linkage (the stage's row() is a template's).
namespace cooling_kernels {

// On the raw offsets of mesh/row_pointers.hpp, as the stage, so that a host row vectorises.
struct Cooling {
  double *U, *W;
  Strides st;
  double tau, T_floor, vol;

  // The cell at offset o; what it adds to the sums is returned (a row sums them in order).
  KOKKOS_FORCEINLINE_FUNCTION void update(long o, double& T_cell, double& energy) const {
    const long sv = st.sv;
    // r sqrt(T) tau / 2 = (2/(3n)) gamma(n, 1) sqrt(T) tau / 2 = gamma(n, T) tau / (3 n T); W is
    // the cell's (T >= T_floor > 0)
    const double n = W[PN * sv + o], T = W[PT * sv + o], gam = W[PGAM * sv + o];
    const double s = 1.0 + gam * tau / (3.0 * n * T);
    const double T_cool = T / (s * s);
    const bool floor = !(T_cool >= T_floor);
    const double T_new = floor ? T_floor : T_cool;
    T_cell = floor ? 1.0 : 0.0;
    energy = floor ? 1.5 * n * (T_floor - T_cool) * vol : 0.0;
    U[IEN * sv + o] += 1.5 * n * (T_new - T);
    rescale_to_temperature<false>(W, sv, o, T_new);
  }

  // Device backends: one cell per thread.
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double& T_cells, double& energy, double&) const {
    double a, b;
    update(st.cell(k, j, i), a, b);
    T_cells += a;
    energy += b;
  }

  // Host backends: a row in vectorised chunks, then the sums in the cells' order.
  KOKKOS_INLINE_FUNCTION void row(int k, int j, int i0, int i1, double& T_cells, double& energy, double&) const {
    const Cooling self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long o0 = st.cell(k, j, 0);
    constexpr int kChunk = 64;
    double sa = 0, sb = 0;
    for (int c0 = i0; c0 < i1; c0 += kChunk) {
      const int c1 = c0 + kChunk < i1 ? c0 + kChunk : i1;
      double a[kChunk], b[kChunk];
      GRANHYDRO_IVDEP
      for (int i = c0; i < c1; ++i) self.update(o0 + i, a[i - c0], b[i - c0]);
      for (int i = 0; i < c1 - c0; ++i) {
        sa += a[i];
        sb += b[i];
      }
    }
    T_cells += sa;
    energy += sb;
  }
};

}  // namespace cooling_kernels

Rkl2StageReport rkl2_stage(const Fields& f, int s, int j, double tau, double T_floor) {
  Rkl2StageReport r;
  launch_stage(f, s, j, tau, T_floor, [&](const Box& b, const auto& stage) {
    reduce_each_row("rkl2_stage", b, stage, r.inadmissible, r.T_floor_cells, r.energy_added);
  });
  return r;
}

void rkl2_stage(const Fields& f, int s, int j, double tau, double T_floor, const DeviceSums<>& report) {
  launch_stage(f, s, j, tau, T_floor, [&](const Box& b, const auto& stage) {
    reduce_each_row_into<kRkl2StageSums>("rkl2_stage", b, stage, report);
  });
}

void rkl2_begin(Fields& f) { std::swap(f.U, f.U0); }

void rkl2_rotate(Fields& f) { std::swap(f.U, f.Y_prev); }

Rkl2StageReport collisional_cooling(const Fields& f, double tau, double T_floor) {
  const cooling_kernels::Cooling cooling{f.U.data(), f.W.data(), Strides::of(f.U), tau, T_floor, f.grid.cell_volume()};
  Rkl2StageReport r;
  reduce_each_row("collisional_cooling", f.grid.interior(), cooling, r.T_floor_cells, r.energy_added, r.inadmissible);
  return r;
}

}  // namespace granhydro
