#include "granhydro/driver/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <type_traits>

#include "granhydro/diagnostics/layer_diagnostics.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/positivity.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "granhydro/numerics/update.hpp"
#include "granhydro/problems/problem.hpp"

namespace granhydro {

namespace {
using HostArray = Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace>;

Grid whole_grid_of(const GridConfig& g) { return Grid::make(g.nx, g.ny, g.nz, g.Lx, g.Ly, g.Lz); }

Grid block_of(const Grid& whole, const Decomposition& d) {
  return d.size() == 1 ? whole : Grid::block(whole, d.block(whole.nx, whole.ny));
}

const Decomposition& checked(const Decomposition& d, const Communicator& comm) {
  if (d.size() != comm.size() || d.rank != comm.rank())
    throw SolverError("the decomposition (" + d.describe() + ", rank " + std::to_string(d.rank) +
                      ") does not match the communicator (" + std::to_string(comm.size()) + " ranks, rank " +
                      std::to_string(comm.rank()) + ")");
  return d;
}
}  // namespace

Simulation::Simulation(const SimConfig& cfg) : Simulation(cfg, Decomposition(), Communicator()) {}

Simulation::Simulation(const SimConfig& cfg, const Decomposition& d, const Communicator& comm)
    : cfg_(cfg),
      decomposition_(checked(d, comm)),
      comm_(comm),
      whole_(whole_grid_of(cfg.grid)),
      fields_(block_of(whole_, d), uses_super_time_stepping(cfg.numerics), uses_fused_stage(cfg.numerics)),
      ghosts_(fields_.grid, d, comm, cfg.grid.periodic_z, cfg.walls),
      plate_(Plate::from(cfg.drive)),
      split_(uses_super_time_stepping(cfg.numerics)),
      fused_stage_(uses_fused_stage(cfg.numerics)) {
  HostArray h("U_init", int(kNCons), fields_.grid.NZ(), fields_.grid.NY(), fields_.grid.NX());
  initial_state(cfg_, fields_.grid, h);
  Kokkos::deep_copy(fields_.U, h);
  refresh_primitives(t_);
}

void Simulation::fill_ghosts(double t) {
  begin_ghosts(t);
  finish_ghosts();
}

void Simulation::begin_ghosts(double t, PrimRange vars) {
  KernelTimes::Scope s(times_, "boundaries");
  ghosts_.begin(fields_.W, plate_.gravity(t), vars);
}

void Simulation::finish_ghosts() {
  if (!ghosts_.in_flight()) return;
  KernelTimes::Scope s(times_, "boundaries");
  ghosts_.finish(fields_.W);
}

void Simulation::each_face_box(const std::function<void(int, const Box&)>& work) {
  const Grid& g = fields_.grid;
  FaceBoxes boxes[3];
  for (int d = 0; d < 3; ++d)
    if (g.active(d)) boxes[d] = ghosts_.face_boxes(d);
  {
    // Unfenced while messages travel: on a GPU the early kernels run while finish_ghosts waits.
    std::optional<KernelTimes::Unfenced> overlap;
    if (ghosts_.in_flight()) overlap.emplace(times_);
    for (int d = 0; d < 3; ++d)
      if (g.active(d) && boxes[d].early.size() > 0) work(d, boxes[d].early);
  }
  finish_ghosts();
  for (int d = 0; d < 3; ++d)
    for (int r = 0; r < boxes[d].lates; ++r) work(d, boxes[d].late[r]);
}

void Simulation::refresh_primitives(double t) { refresh_primitives(t, counters_, 1.0); }

void Simulation::refresh_primitives(double t, Counters& tally, double weight, bool in_flight, bool reuse_g0) {
  FloorReport r;
  {
    KernelTimes::Scope s(times_, "primitives");
    r = compute_primitives(fields_, cfg_.granular, cfg_.floors, reuse_g0);
  }
  // The messages travel during the reduction below (and, in_flight, the first fluxes).
  begin_ghosts(t);
  reduce_over_ranks(kFloorReportSums, r, &Communicator::sum, comm_);
  if (r.bad_cells > 0) {
    finish_ghosts();
    fail_bad_state("primitives");
  }
  feed(tally, r, kFloorFeeds, weight);
  if (!in_flight) finish_ghosts();
}

void Simulation::fail_bad_state(const char* where) {
  BadCell b = find_bad_cell(fields_);  // this rank's first, in global indices
  if (b.i >= 0) {
    b.i += fields_.grid.ox;
    b.j += fields_.grid.oy;
  }
  if (comm_.size() > 1) {  // the whole grid's first bad cell (the serial run's), on every rank
    const Grid& w = whole_;
    double first = b.i >= 0 ? (double(b.k) * w.ny + b.j) * w.nx + b.i : 1e300;
    comm_.min(&first, 1);
    const bool mine = b.i >= 0 && (double(b.k) * w.ny + b.j) * w.nx + b.i == first;
    double v[kNCons + 3] = {0};
    if (mine) {
      for (int q = 0; q < kNCons; ++q) v[q] = b.u[q];
      v[kNCons] = b.i;
      v[kNCons + 1] = b.j;
      v[kNCons + 2] = b.k;
    }
    comm_.sum(v, kNCons + 3);
    if (first < 1e300) {
      for (int q = 0; q < kNCons; ++q) b.u[q] = v[q];
      b.i = int(v[kNCons]);
      b.j = int(v[kNCons + 1]);
      b.k = int(v[kNCons + 2]);
    }
  }
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "non-finite or non-positive state (%s) at step %ld, t = %.9g, cell (i,j,k) = (%d,%d,%d): "
                "n = %g, n u = (%g, %g, %g), E = %g",
                where, step_, t_, b.i, b.j, b.k, b.u[IDN], b.u[IMX], b.u[IMY], b.u[IMZ], b.u[IEN]);
  throw SolverError(msg);
}

bool Simulation::rhs_and_update(double t_stage, double dt, double a, double b, double flux_weight, Counters& tally,
                                double& plate, double& ceiling) {
  const NumericsConfig& nc = cfg_.numerics;
  const double g_eff = plate_.gravity(t_stage);
  const bool z_walls = !cfg_.grid.periodic_z;
  FluxParams fp{cfg_.granular, nc.limiter, nc.riemann, WallRules::of(cfg_.walls, z_walls), z_walls, g_eff};
  const bool loss = nc.collisional_loss && !split_;  // split: integrated exactly, apart
  const bool transport = nc.transport && !split_;
  each_face_box([&](int d, const Box& faces) {
    {
      KernelTimes::Scope s(times_, "inviscid_flux");
      inviscid_flux(fields_, d, fp, faces);
    }
    if (transport) {
      KernelTimes::Scope s(times_, "viscous_flux");
      viscous_flux(fields_, d, fp, faces);  // onto the inviscid flux of the same faces
    }
  });
  double flagged;
  {
    KernelTimes::Scope s(times_, "update");
    const bool centred_work = nc.integrator == Integrator::euler;  // numerics/update.hpp
    flagged = comm_.sum(update_stage(fields_, StageParams{dt, a, b, g_eff, loss, centred_work}));
  }
  bool ok = true;
  if (flagged > 0) {
    KernelTimes::Scope s(times_, "positivity_fallback");
    const FallbackParams pp{cfg_.granular, dt, a, b, g_eff, loss, !cfg_.grid.periodic_z};
    const FallbackReport rep = positivity_fallback(fields_, ghosts_.halo(), pp, flagged, comm_);
    tally.fallback_cells += rep.cells;
    ok = rep.unresolved == 0;
  }
  if (!cfg_.grid.periodic_z && fields_.grid.active(2)) {
    // The wall fluxes of this stage enter the step with the stage's weight in the RK combination.
    KernelTimes::Scope s(times_, "diagnostics");
    const WallForces w = wall_forces_over_ranks();
    plate += flux_weight * w.plate;
    ceiling += flux_weight * w.ceiling;
  }
  return ok;
}

bool Simulation::hyperbolic_step(double dt, Counters& tally, double& plate, double& ceiling) {
  if (split_) {
    KernelTimes::Scope s(times_, "update");
    Kokkos::deep_copy(fields_.U0, fields_.U);  // the RK base (explicit: step() copied it already)
  }
  if (cfg_.numerics.integrator == Integrator::euler)
    return rhs_and_update(t_, dt, 0.0, 1.0, 1.0, tally, plate, ceiling);
  // Heun: U = U0/2 + (U1 + dt L(U1))/2 = U0 + dt (L(U0) + L(U1))/2, so each stage's fluxes
  // weigh 1/2, and a floor applied to U1 keeps half its weight.
  if (!rhs_and_update(t_, dt, 0.0, 1.0, 0.5, tally, plate, ceiling)) return false;
  refresh_primitives(t_ + dt, tally, 0.5, true);  // the fluxes land the ghosts
  return rhs_and_update(t_ + dt, dt, 0.5, 0.5, 0.5, tally, plate, ceiling);
}

bool Simulation::try_step(double dt, Counters& tally) {
  if (split_) return try_split_step(dt, tally);
  double plate = 0, ceiling = 0;
  if (!hyperbolic_step(dt, tally, plate, ceiling)) return false;
  diag_.plate_force = plate;
  diag_.ceiling_force = ceiling;
  info_.sts_stages = 0;
  return true;
}

double Simulation::choose_dt(double dt_cap, double& dt_free) {
  const NumericsConfig& nc = cfg_.numerics;
  {
    KernelTimes::Scope s(times_, "step_limits");
    limits_ = limits_over_ranks(step_limits(fields_, nc.transport, nc.collisional_loss, split_));
  }
  // The candidates, smallest wins (ties: the first named).
  double dt = nc.cfl * limits_.acoustic;
  StepBound bound = StepBound::acoustic;
  auto consider = [&](double candidate, StepBound b) {
    if (candidate < dt) {
      dt = candidate;
      bound = b;
    }
  };
  consider(nc.positivity_cfl * limits_.positivity, StepBound::positivity);
  if (split_) {
    // Each half step of RKL2 covers dt/2 <= reach(s_max) * the Euler limit of the parabolic part.
    const double reach = 2.0 * rkl2_reach(nc.sts_max_stages) * nc.cfl_diffusive;
    consider(reach * limits_.viscous, StepBound::viscous);
    consider(reach * limits_.thermal, StepBound::thermal);
  } else {
    consider(nc.cfl_diffusive * limits_.viscous, StepBound::viscous);
    consider(nc.cfl_diffusive * limits_.thermal, StepBound::thermal);
    consider(nc.cfl_diffusive * limits_.cooling, StepBound::cooling);
  }
  if (step_ > 0 && dt_last_ > 0) consider(nc.dt_growth * dt_last_, StepBound::growth);
  consider(nc.dt_max, StepBound::dt_max);
  dt_free = dt;  // before landing on an output time: the growth cap starts from this
  consider(dt_cap, StepBound::output);
  info_.bound = bound;
  if (!(dt_free >= nc.dt_min)) {
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "time step %.3g fell below numerics.dt_min = %.3g at step %ld, t = %.9g (limits: acoustic "
                  "%.3g, viscous %.3g, thermal %.3g, cooling %.3g)",
                  dt_free, nc.dt_min, step_, t_, limits_.acoustic, limits_.viscous, limits_.thermal, limits_.cooling);
    throw SolverError(msg);
  }
  return dt;
}

double Simulation::step(double dt_cap) {
  double dt_free = 0;
  double dt = choose_dt(dt_cap, dt_free);
  // Where a retaken step restarts: U0 (the RK base) for the explicit step, U_step for the split
  // one, whose sub-steps use U0 as their own base.
  const Array4& start = split_ ? fields_.U_step : fields_.U0;
  {
    KernelTimes::Scope s(times_, "update");
    Kokkos::deep_copy(start, fields_.U);
  }
  constexpr int kMaxRetries = 30;
  for (int attempt = 0;; ++attempt) {
    Counters tally;
    if (try_step(dt, tally)) {
      // W from U afresh at the end of every step (the split step's sub-steps rescale it in place,
      // equal to round-off): so W is a function of U alone and a restart continues bit for bit.
      // The split step's density has not changed since its last pass (after H): g0's pow is reused.
      refresh_primitives(t_ + dt, tally, 1.0, false, true);
      counters_ += tally;
      break;
    }
    // The first-order fallback is positivity-preserving only under its CFL condition on the
    // stage's own state; a second stage faster than the first can break it. Retake the step
    // from U0 with half the dt (what it added to the state is discarded with it).
    if (attempt == kMaxRetries) fail_bad_state("positivity fallback, step retaken 30 times");
    counters_.step_retries += 1;
    info_.bound = StepBound::retry;
    Kokkos::deep_copy(fields_.U, start);
    Counters discard;
    refresh_primitives(t_, discard, 0.0);
    dt *= 0.5;
    dt_free = std::fmin(dt_free, dt);
  }
  t_ += dt;
  ++step_;
  dt_last_ = dt_free;
  dt_taken_ = dt;
  if (per_step_diagnostics_) state_diagnostics();
  return dt;
}

bool Simulation::step_towards(double t) {
  const double remaining = t - t_;
  const double dt = step(remaining);
  // land exactly: the step took the whole remainder (up to round-off in t_ + dt)
  if (dt >= remaining * (1 - 1e-12)) {
    t_ = t;
    return true;
  }
  return false;
}

void Simulation::advance_to(double t) {
  while (t_ < t) step_towards(t);
}

void Simulation::advance_steps(long n) {
  for (long s = 0; s < n; ++s) step();
}

Totals Simulation::totals() const {
  Totals t = granhydro::totals(fields_);
  reduce_over_ranks(kTotalsSums, t, &Communicator::sum, comm_);
  return t;
}

WallForces Simulation::wall_forces_over_ranks() const {
  WallForces f = wall_forces(fields_);
  reduce_over_ranks(kWallForceSums, f, &Communicator::sum, comm_);
  return f;
}

StepLimits Simulation::limits_over_ranks(StepLimits l) const {
  if (comm_.size() > 1) {
    reduce_over_ranks(kStepLimitMinima, l, &Communicator::min, comm_);
    reduce_over_ranks(kStepRateMaxima, l, &Communicator::max, comm_);
    l.positivity = 1.0 / (l.rate[0] + l.rate[1] + l.rate[2]);
  }
  return l;
}

static_assert(std::is_same_v<LayerGuesses, PercentileGuesses<3>>, "Simulation::layer_guesses_ is the layer's");

const StepDiagnostics& Simulation::state_diagnostics() {
  if (diag_.state_step != step_) {
    KernelTimes::Scope s(times_, "layer_diagnostics");
    layer_diagnostics(fields_, cfg_.granular, cfg_.output.mass_fraction, diag_, comm_, !cfg_.grid.periodic_z,
                      &layer_guesses_);
    diag_.state_step = step_;
  }
  return diag_;
}

double Simulation::mass_fraction_max(CellQuantity q) { return mass_fraction_max(q, cfg_.output.mass_fraction); }

double Simulation::mass_fraction_max(CellQuantity q, double fraction) {
  return mass_fraction_maximum(fields_, q, fraction, comm_);
}

}  // namespace granhydro
