#include "granhydro/numerics/update.hpp"

#include "granhydro/mesh/loops.hpp"
#include "granhydro/mesh/row_pointers.hpp"
#include "granhydro/numerics/positivity.hpp"

namespace granhydro {
namespace {

// On the raw offsets of mesh/row_pointers.hpp, branch-free, so that a host row vectorises;
// Active: the active directions (mesh/row_pointers.hpp).
template <int Active>
struct UpdateStage {
  double *U, *flag;
  const double *U0, *W, *Fx, *Fy, *Fz;
  Strides st;
  double dt, a, b, g_eff;
  double idx, idy, idz;  // 1/spacing (of the active directions)
  bool loss, centred_work;

  // The cell at offset o; returns 1 when its candidate was not admissible (left unwritten).
  KOKKOS_FORCEINLINE_FUNCTION int update(const long o) const {
    const long sv = st.sv;
    double div[kNCons] = {0, 0, 0, 0, 0};
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) {
      const long c = v * sv + o;
      if constexpr ((Active & 1) != 0) div[v] += (Fx[c + 1] - Fx[c]) * idx;
      if constexpr ((Active & 2) != 0) div[v] += (Fy[c + st.sj] - Fy[c]) * idy;
      if constexpr ((Active & 4) != 0) div[v] += (Fz[c + st.sk] - Fz[c]) * idz;
    }
    const double n = W[PN * sv + o];
    double S[kNCons] = {0, 0, 0, 0, 0};
    S[IMZ] = -n * g_eff;
    // The work -g m_z with the start-of-stage m_z (Heun's stages average it exactly), or with the
    // time-centred (m_z + m_z^new)/2 (forward Euler; numerics/update.hpp says why).
    const double mz = U[IMZ * sv + o];
    const double mz_work = centred_work ? mz + 0.5 * dt * (S[IMZ] - div[IMZ]) : mz;
    const double gam = W[PGAM * sv + o];  // read whether or not it is used: no conditional load
    S[IEN] = -mz_work * g_eff - (loss ? gam : 0.0);
    double u[kNCons];
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) {
      const double stage = U[v * sv + o] + dt * (S[v] - div[v]);
      const double combined = a * U0[v * sv + o] + b * stage;
      u[v] = a == 0.0 ? stage : combined;
    }
    // Only an admissible candidate is written; the others keep their input and are flagged for
    // the first-order fallback (numerics/positivity). admissible() without its early returns.
    const double ekin = 0.5 * (u[IMX] * u[IMX] + u[IMY] * u[IMY] + u[IMZ] * u[IMZ]) / u[IDN];
    const bool ok = (u[IDN] - u[IDN] == 0.0) & (u[IMX] - u[IMX] == 0.0) & (u[IMY] - u[IMY] == 0.0) &
                    (u[IMZ] - u[IMZ] == 0.0) & (u[IEN] - u[IEN] == 0.0) & (u[IDN] > 0.0) & (u[IEN] - ekin > 0.0);
    GRANHYDRO_UNROLL
    for (int v = 0; v < kNCons; ++v) U[v * sv + o] = ok ? u[v] : U[v * sv + o];
    flag[o] = ok ? 0.0 : 1.0;
    return ok ? 0 : 1;
  }

  // Device backends: one cell per thread.
  KOKKOS_INLINE_FUNCTION void operator()(const int k, const int j, const int i, double& flagged) const {
    flagged += update(st.cell(k, j, i));
  }

  // Host backends: a row, vectorised (an integer count: a sum of doubles would have to keep its order).
  KOKKOS_INLINE_FUNCTION void row(const int k, const int j, const int i0, const int i1, double& flagged) const {
    const UpdateStage self = *this;  // the stores cannot alias a local copy: its members stay in registers
    const long o0 = st.cell(k, j, 0);
    int count = 0;
    GRANHYDRO_IVDEP
    for (int i = i0; i < i1; ++i) count += self.update(o0 + i);
    flagged += count;
  }
};

}  // namespace

double update_stage(const Fields& f, const StageParams& p) {
  const Grid& gr = f.grid;
  double flagged = 0;
  with_active_mask(gr, [&](auto mask) {
    const double* none = nullptr;
    const UpdateStage<decltype(mask)::value> stage{f.U.data(),
                                                   f.flag.data(),
                                                   f.U0.data(),
                                                   f.W.data(),
                                                   gr.active(0) ? f.F[0].data() : none,
                                                   gr.active(1) ? f.F[1].data() : none,
                                                   gr.active(2) ? f.F[2].data() : none,
                                                   Strides::of(f.U),
                                                   p.dt,
                                                   p.a,
                                                   p.b,
                                                   p.g_eff,
                                                   gr.active(0) ? 1.0 / gr.dx : 0.0,
                                                   gr.active(1) ? 1.0 / gr.dy : 0.0,
                                                   gr.active(2) ? 1.0 / gr.dz : 0.0,
                                                   p.collisional_loss,
                                                   p.centred_work};
    flagged = sum_each_row("update_stage", gr.interior(), stage);
  });
  return flagged;
}

}  // namespace granhydro
