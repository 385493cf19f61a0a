#pragma once
// The host-side simulation driver: owns the fields, the clock, adaptive dt, the plate motion and
// the floor/cap accounting. It calls named kernels (numerics/, boundary/, diagnostics/) and holds
// no execution policies itself. Usable from tests: set up, advance, read fields back.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "granhydro/boundary/ghost_cells.hpp"
#include "granhydro/boundary/plate.hpp"
#include "granhydro/config/run_config.hpp"
#include "granhydro/diagnostics/percentile_guess.hpp"
#include "granhydro/diagnostics/step_bound.hpp"
#include "granhydro/diagnostics/step_diagnostics.hpp"
#include "granhydro/diagnostics/totals.hpp"
#include "granhydro/driver/kernel_timer.hpp"
#include "granhydro/driver/solver_error.hpp"
#include "granhydro/driver/tallies.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/numerics/timestep.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"

namespace granhydro {

// How the last step went.
struct StepInfo {
  StepBound bound = StepBound::acoustic;
  int sts_stages = 0;  // RKL2 stages of the step (both half steps), 0 when explicit
};

// A primitive state at a point, for tests and custom set-ups: n, velocity, T.
struct PointState {
  double n = 0, u[3] = {0, 0, 0}, T = 0;
};
using StateFunction = std::function<PointState(double x, double y, double z)>;

class Simulation {
 public:
  explicit Simulation(const SimConfig& cfg);  // allocates and sets the configured initial state
  // One rank's block of a decomposed run (parallel/decomposition.hpp): every rank of `comm`
  // constructs its own, and then calls every method below together (they reduce over the ranks).
  // The state is the serial run's, bit for bit, whatever the decomposition: the fluxes are local
  // and dt is a minimum. Sums (totals, forces, the floors' mass) may differ in the last bits.
  Simulation(const SimConfig& cfg, const Decomposition& d, const Communicator& comm);

  // One step of at most dt_cap (and the CFL limit, the growth cap, dt_max). Returns the dt taken.
  double step(double dt_cap = 1e300);
  // One step towards time t, shortened to land on it exactly; true when it landed.
  bool step_towards(double t);
  // Step until time t exactly (the last step is shortened to land on it).
  void advance_to(double t);
  // Take exactly n steps.
  void advance_steps(long n);

  double time() const { return t_; }
  long steps() const { return step_; }
  double last_dt() const { return dt_last_; }         // the last step's dt before landing cuts
  double last_dt_taken() const { return dt_taken_; }  // the dt the last step actually took
  const Grid& grid() const { return fields_.grid; }   // this rank's block (the whole grid unless decomposed)
  const Grid& whole_grid() const { return whole_; }
  const Decomposition& decomposition() const { return decomposition_; }
  const Communicator& communicator() const { return comm_; }
  const Plate& plate() const { return plate_; }
  const SimConfig& config() const { return cfg_; }
  const Counters& counters() const { return counters_; }
  const StepLimits& limits() const { return limits_; }
  // The wall forces of the last step and, when per-step diagnostics are on, the layer statistics
  // of the state after it (diagnostics/step_diagnostics.hpp).
  const StepDiagnostics& diagnostics() const { return diag_; }
  // The same with the layer statistics of the current state, computed now if the steps have not
  // (the initial state, a run without per-step diagnostics).
  const StepDiagnostics& state_diagnostics();
  // How often the layer statistics' search found its answer where the last one was (the counts).
  const PercentileGuesses<3>& layer_guesses() const { return layer_guesses_; }
  const StepInfo& last_step() const { return info_; }
  bool split() const { return split_; }  // RKL2 super-time-stepping of the parabolic part
  // Evaluate the layer statistics (1%-mass Ma, |dp/dz|, |dp/dx|, mean |u_x|, z_cm) after every
  // step (off by default: tests that do not need them).
  void set_per_step_diagnostics(bool on) { per_step_diagnostics_ = on; }
  KernelTimes& kernel_times() { return times_; }
  const Fields& fields() const { return fields_; }

  Totals totals() const;
  // Mass-weighted upper percentile of a quantity (BD11 §IV: its "1%-of-mass maximum"), exact, on
  // the current state; by default at output.mass_fraction.
  double mass_fraction_max(CellQuantity q);
  double mass_fraction_max(CellQuantity q, double fraction);

  // Replace the state by a primitive-state function of the cell centre (host; tests, set-ups).
  void set_state(const StateFunction& fn);
  // The whole grid's interior (gathered from every rank of a decomposed run, on every rank):
  // One primitive variable (Prim index), nz*ny*nx values, i fastest.
  std::vector<double> primitive(int var);
  // The conserved state, ((v*nz + k)*ny + j)*nx + i; and its inverse, restore (restart; from the
  // whole state, each rank taking its block, or from this rank's block alone).
  // root_only: on rank 0 alone (the others get an empty array), for what rank 0 writes.
  std::vector<double> conserved(bool root_only = false) const;
  // This rank's block of it (nvar x its cells, i fastest): what a rank writes by blocks.
  std::vector<double> conserved_block() const;
  // An interior array of this rank's block (nvar x its cells, i fastest) as the whole grid's,
  // gathered from every rank (collective; on rank 0 alone with root_only); the array itself with
  // one rank.
  std::vector<double> whole_interior(const std::vector<double>& block, int nvar, bool root_only = false) const {
    return gather_whole(block, nvar, root_only);
  }
  void restore(const std::vector<double>& u, double t, long step, double dt_last, const Counters& c);

 private:
  // W from U, ghosts filled for time t; checks the state. Floors are added to `tally` with the
  // weight the rest of the step gives the state (1 at the end of a step).
  // in_flight: leave the halo messages travelling (begin_ghosts) for the fluxes to land.
  // reuse_g0: compute_primitives's (the Granular is the run's own).
  void refresh_primitives(double t, Counters& tally, double weight, bool in_flight = false, bool reuse_g0 = false);
  void refresh_primitives(double t);  // into counters_, weight 1
  // W's ghosts for time t (boundary/ghost_cells.hpp), timed. begin_ghosts leaves a decomposed
  // run's messages in flight and finish_ghosts lands them; between the two only work that reads no
  // late ghost: each_face_box's early faces, the plate and ceiling faces (each reads its own
  // interior column).
  void fill_ghosts(double t);
  void begin_ghosts(double t, PrimRange vars = {});  // vars: the variables whose ghosts the next kernels read
  void finish_ghosts();
  // work(dir, faces) over every active direction's interior faces, as boxes: with ghosts in flight,
  // first the faces that read none of them, then, once landed, the rest.
  void each_face_box(const std::function<void(int, const Box&)>& work);
  // One stage; false when the positivity fallback left a cell inadmissible (the step is retaken).
  bool rhs_and_update(double t_stage, double dt, double a, double b, double flux_weight, Counters& tally, double& plate,
                      double& ceiling);
  bool try_step(double dt, Counters& tally);
  // The RK step of everything (explicit) or of the hyperbolic part alone (split).
  bool hyperbolic_step(double dt, Counters& tally, double& plate, double& ceiling);
  // The split step (driver/split_step.cpp): C(dt/2) P(dt/2) H(dt) P(dt/2) C(dt/2).
  bool try_split_step(double dt, Counters& tally);
  // P over tau by RKL2 from the current state at time t; adds the wall impulses per tau and the
  // stages used; false when a stage was inadmissible.
  // first_half: the step's opening half, whose limits are those dt was chosen with.
  bool parabolic_substep(double t, double tau, bool first_half, Counters& tally, double& plate, double& ceiling,
                         int& stages);
  void collisional_cooling_substep(double t, double tau, Counters& tally, bool ghosts);
  // dt from the limits and the caps, and what bound it.
  double choose_dt(double dt_cap, double& dt_free);
  [[noreturn]] void fail_bad_state(const char* where);

  // Reductions over the ranks of a decomposed run (identities on one rank).
  WallForces wall_forces_over_ranks() const;
  StepLimits limits_over_ranks(StepLimits l) const;
  // This rank's block of an interior array of the whole grid (nvar x cells) and back.
  std::vector<double> gather_whole(const std::vector<double>& block, int nvar, bool root_only = false) const;

  SimConfig cfg_;
  Decomposition decomposition_;
  Communicator comm_;
  Grid whole_;
  Fields fields_;
  GhostCells ghosts_;
  Plate plate_;
  double t_ = 0, dt_last_ = 0, dt_taken_ = 0;
  long step_ = 0;
  Counters counters_;
  StepLimits limits_;
  StepDiagnostics diag_;
  // The layer statistics' last answers, tried first at the next step (diagnostics/percentile_guess.hpp).
  PercentileGuesses<3> layer_guesses_;
  bool per_step_diagnostics_ = false;
  bool split_ = false;
  bool fused_stage_ = false;  // RKL2 stages by the fused kernel (numerics.rkl2_kernel)
  StepInfo info_;
  KernelTimes times_;
  // A half step's RKL2 stage sums, left on the device until its end (driver/split_step.cpp).
  using StageSums = Kokkos::View<double*, ExecSpace::memory_space>;
  StageSums stage_sums_;
  HostMirror<StageSums> stage_sums_host_;
};

}  // namespace granhydro
