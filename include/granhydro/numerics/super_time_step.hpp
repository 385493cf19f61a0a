#pragma once
// RKL2 super-time-stepping of the parabolic terms (Meyer, Balsara & Aslam 2014, J. Comput. Phys.
// 257, 594: "A stabilized Runge-Kutta-Legendre method for explicit super-time-stepping of parabolic
// and mixed equations"), and the exact local integration of the collisional loss.
//
// The split step (driver/split_step.cpp) is Strang's: C(dt/2) P(dt/2) H(dt) P(dt/2) C(dt/2), with
// H the hyperbolic SSP-RK2 step (fluxes, gravity, positivity fallback), P the Navier-Stokes stress
// and heat flux with their work terms and wall conditions, and C the collisional cooling.
//
// P over tau is s RKL2 stages, each one evaluation M(Y) = -div F_visc(Y) with the ghosts (walls)
// refilled for Y. With Y_0 = U:
//   Y_1 = Y_0 + mu~_1 tau M(Y_0)
//   Y_j = mu_j Y_{j-1} + nu_j Y_{j-2} + (1 - mu_j - nu_j) Y_0 + mu~_j tau M(Y_{j-1}) + gamma~_j tau M(Y_0)
// and U(tau) = Y_s. It is second order for any s >= 2 and stable for tau up to (s^2 + s - 2)/4
// times the forward-Euler limit of M, so the stage count grows only as the square root of the
// ratio of tau to that limit. Mass is untouched (no mass flux), momentum and energy change only by
// face fluxes (conservative, like every stage), so n > 0 holds through the stages. The internal
// energy is held at the temperature floor (counted, its energy with the weight that carries Y_j
// into Y_s: rkl2_survival); a non-finite stage is not written and reported, and the driver
// retakes the step with half the dt.
//
// A stage is taken by one of two sets of kernels with the same arithmetic, so the same bits
// (numerics.rkl2_kernel): the split pair, viscous_flux on every face into F and then rkl2_stage,
// or the fused parabolic_stage, which forms each cell's face fluxes itself and writes W(Y_j) into
// W_next while its neighbours read W(Y_{j-1}): 44 doubles a cell and stage instead of 90 in 3D
// (docs/performance.md). The fused stage is the default on every backend: on a GPU for its bytes,
// on host cores since each face inside a block of rows is computed once there (parabolic_stage.cpp):
// the faster in 3D whole runs on this project's 2-core machine, even with the split pair in
// quasi-2D.
//
// The density-gradient heat flux -dufour grad n of the Garzo-Dufty closure is not diffusive in
// T: dufour ~ T^{3/2} makes -div(dufour grad n) a first-derivative (advective) term in T, whose
// eigenvalues are not the negative reals RKL2's stability polynomial is built for. P therefore
// holds it fixed at its value at the half step's start (n is fixed through P, so grad n is; the
// stages do not rescale W(PDUF) with T): the stages step dY/dt = M_diff(Y) + S with a constant
// source S, for which RKL2's stability bound is M_diff's alone. Holding dufour's T-dependence
// over tau is first order in that small term (zero at e = 1); the explicit-stages path
// (numerics.parabolic = "explicit") re-evaluates it every stage. docs/numerics.md.
//
// C: at fixed n and u the loss gives dT/dt = -r T^{3/2}, r = (2/(3n)) gamma(n, 1) (g0 depends on n
// only), solved exactly: T(tau) = T / (1 + r sqrt(T) tau / 2)^2. Exact, so it is positive for any
// tau, needs no time-step limit, and keeps Strang's second order; Haff's law is reproduced to
// round-off.
#include <cstddef>

#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {

// Smallest s >= 2 whose stability reach (s^2 + s - 2)/4 covers ratio = tau / dt_euler.
int rkl2_stages(double ratio);
// (s^2 + s - 2)/4: tau / dt_euler an s-stage RKL2 step stays stable for.
double rkl2_reach(int s);

// The coefficients of stage j (1..s) of an s-stage step (mu, nu unused at j = 1).
struct Rkl2Coefficients {
  double mu = 0, nu = 0, mu_tilde = 0, gamma_tilde = 0;
};
Rkl2Coefficients rkl2_coefficients(int s, int j);

// How much of a change made to Y_j (a floor after stage j; j = 0 is Y_0) survives in Y_s when the
// operator is left out: the weight a floor's mass and energy enter the accounting with.
double rkl2_survival(int s, int j);

// A quantity linear in the evaluations M(Y_{j-1}) (the wall impulse per tau), combined as the
// stages combine them: after the s-th add(), value() is its share of Y_s - Y_0, over tau.
class Rkl2Combination {
 public:
  explicit Rkl2Combination(int s) : s_(s) {}
  void add(int j, double w);  // w: the quantity from the evaluation of stage j, M(Y_{j-1})
  double value() const { return last_; }

 private:
  int s_;
  double w0_ = 0, last_ = 0, before_last_ = 0;
};

// Stage j of s over tau: Y_j from U = Y_{j-1}, U0 = Y_0, Fields::Y_prev = Y_{j-2} and Fields::F (the
// viscous fluxes of Y_{j-1}), written over Y_prev; then rkl2_rotate makes it U (and Y_{j-1} the new
// Y_prev): the three states rotate through two arrays and U0, with no copy. Y_0 is read from U0
// wherever it enters: as Y_{j-1} in stage 1 and as Y_{j-2} in stage 2, so U's content is not read
// in stage 1 nor Y_prev's in stage 2, and rkl2_begin can move the state into U0 by a swap. Stage 1
// also stores M(Y_0) in Fields::M0. The interior
// primitives W follow without an EOS evaluation (n, hence g0, is fixed: p, c, the transport
// coefficients and gamma scale with powers of T), with the temperature floor applied and counted
// (an internal energy <= 0 included); the ghosts are left to the caller. A cell whose candidate is
// not finite is left unwritten.
struct Rkl2StageReport {
  double inadmissible = 0;   // non-finite cells left unwritten (the step must be retaken)
  double T_floor_cells = 0;  // cells raised to the temperature floor
  double energy_added = 0;   // the energy that added (in Y_j; weigh it with rkl2_survival)
};
Rkl2StageReport rkl2_stage(const Fields& f, int s, int j, double tau, double T_floor);
// The same with the report left in `report` (kRkl2StageSums doubles in the kernels' memory, in the
// members' order) for the host to read with the other stages' (driver/split_step.cpp): no wait.
inline constexpr std::size_t kRkl2StageSums = 3;
static_assert(sizeof(Rkl2StageReport) == kRkl2StageSums * sizeof(double), "a report member left out");
void rkl2_stage(const Fields& f, int s, int j, double tau, double T_floor, const DeviceSums<>& report);

// The fused stage: the same stage with M(Y_{j-1}) formed from the viscous fluxes of each cell's own
// faces (p: the run's flux parameters, add_to_inviscid unused), which never go through F; only the
// plate's and the ceiling's faces are read from F[2], where viscous_flux must have put them (with
// their rules) for this stage. W(Y_j) goes into Fields::W_next, the ghosts of W(Y_{j-1}) in W must be
// filled, W_next's n and dufour must be W's (rkl2_begin_primitives, once a half step), and
// rkl2_rotate_primitives then makes W_next W. On `cells`, a box of interior cells (a
// decomposed run's inner cells first, while its messages travel). The same bits as viscous_flux on
// every face followed by rkl2_stage; of the report, the counts too, and the floor energy's sum to
// its last bits where a host thread's rows come in another order (several j: mesh/loops.hpp).
struct FluxParams;
// Whether a run takes its RKL2 stages fused (numerics.rkl2_kernel; automatic: fused).
bool uses_fused_stage(const NumericsConfig& n);
// cell_by_cell: one cell per index on every backend, the device path (tests: a host backend takes
// rows otherwise); the same bits, its sums in another order.
void parabolic_stage(const Fields& f, const FluxParams& p, int s, int j, double tau, double T_floor, const Box& cells,
                     const DeviceSums<>& report, bool cell_by_cell = false);
void rkl2_rotate_primitives(Fields& f);  // swap W and W_next after a fused stage
// Before a half step's fused stages: W's n and dufour, which the stages keep, into W_next, ghosts
// included, so that the stages write only what changes (10 of W's 12 variables) and the two arrays
// hold the same n and dufour through the half step, whichever is W.
void rkl2_begin_primitives(const Fields& f);

void rkl2_begin(Fields& f);   // Y_0 = U into U0 by swapping the two arrays (U is then stale)
void rkl2_rotate(Fields& f);  // swap U and Y_prev after a stage

// U -> the exact cooling of every interior cell over tau, from the primitives W of U, and W with
// it (rescaled at fixed n, as in a stage), the temperature floor applied and counted; the ghosts are
// left to the caller. (`inadmissible` is always 0: the solution stays positive.)
Rkl2StageReport collisional_cooling(const Fields& f, double tau, double T_floor);

}  // namespace granhydro
