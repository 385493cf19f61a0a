#include "granhydro/driver/simulation.hpp"

#include <cmath>
#include <cstdio>

#include "granhydro/boundary/walls.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/update.hpp"

namespace granhydro {

namespace {
using HostArray = Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace>;
}

Simulation::Simulation(const SimConfig& cfg)
    : cfg_(cfg),
      fields_(Grid::make(cfg.grid.nx, cfg.grid.ny, cfg.grid.nz, cfg.grid.Lx, cfg.grid.Ly, cfg.grid.Lz)),
      halo_(std::make_unique<PeriodicHalo>(fields_.grid, cfg.grid.periodic_z)),
      plate_(Plate::from(cfg.drive)) {
  HostArray h("U_init", int(kNCons), fields_.grid.NZ(), fields_.grid.NY(), fields_.grid.NX());
  initial_state(cfg_, fields_.grid, h);
  Kokkos::deep_copy(fields_.U, h);
  refresh_primitives(t_);
}

void Simulation::fill_ghosts(double t) {
  KernelTimes::Scope s(times_, "boundaries");
  halo_->exchange(fields_.W);
  const double g_eff = plate_.g > 0 ? plate_.g_eff(t) : 0.0;
  if (!cfg_.grid.periodic_z) fill_wall_ghosts(fields_.W, fields_.grid, cfg_.walls, g_eff);
}

void Simulation::refresh_primitives(double t) {
  FloorReport r;
  {
    KernelTimes::Scope s(times_, "primitives");
    r = compute_primitives(fields_, cfg_.granular, cfg_.floors);
  }
  if (r.bad_cells > 0) fail_bad_state("primitives");
  counters_.nu_floor_cells += r.nu_floor_cells;
  counters_.mass_added += r.mass_added;
  counters_.T_floor_cells += r.T_floor_cells;
  counters_.energy_added += r.energy_added;
  counters_.cap_cells += r.cap_cells;
  fill_ghosts(t);
}

void Simulation::fail_bad_state(const char* where) {
  const BadCell b = find_bad_cell(fields_);
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "non-finite or non-positive state (%s) at step %ld, t = %.9g, cell (i,j,k) = (%d,%d,%d): "
                "n = %g, n u = (%g, %g, %g), E = %g",
                where, step_, t_, b.i, b.j, b.k, b.u[IDN], b.u[IMX], b.u[IMY], b.u[IMZ], b.u[IEN]);
  throw SolverError(msg);
}

void Simulation::rhs_and_update(double t_stage, double dt, double a, double b) {
  const NumericsConfig& nc = cfg_.numerics;
  const double g_eff = plate_.g > 0 ? plate_.g_eff(t_stage) : 0.0;
  FluxParams fp{cfg_.granular, nc.limiter, nc.riemann, cfg_.walls, !cfg_.grid.periodic_z, g_eff};
  for (int d = 0; d < 3; ++d) {
    if (!fields_.grid.active(d)) continue;
    {
      KernelTimes::Scope s(times_, "inviscid_flux");
      inviscid_flux(fields_, d, fp);
    }
    if (nc.transport) {
      KernelTimes::Scope s(times_, "viscous_flux");
      viscous_flux(fields_, d, fp);
    }
  }
  KernelTimes::Scope s(times_, "update");
  update_stage(fields_, StageParams{dt, a, b, g_eff, nc.collisional_loss});
}

double Simulation::step(double dt_cap) {
  const NumericsConfig& nc = cfg_.numerics;
  {
    KernelTimes::Scope s(times_, "step_limits");
    limits_ = step_limits(fields_, cfg_.granular, nc.transport, nc.collisional_loss);
  }
  double dt = limits_.dt(nc.cfl, nc.cfl_diffusive);
  if (step_ > 0 && dt_last_ > 0) dt = std::fmin(dt, nc.dt_growth * dt_last_);
  dt = std::fmin(dt, nc.dt_max);
  const double dt_free = dt;  // before landing on an output time: the growth cap starts from this
  dt = std::fmin(dt, dt_cap);
  if (!(dt_free >= nc.dt_min)) {
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "time step %.3g fell below numerics.dt_min = %.3g at step %ld, t = %.9g (limits: acoustic "
                  "%.3g, viscous %.3g, thermal %.3g, cooling %.3g)",
                  dt_free, nc.dt_min, step_, t_, limits_.acoustic, limits_.viscous, limits_.thermal,
                  limits_.cooling);
    throw SolverError(msg);
  }
  if (nc.integrator == Integrator::euler) {
    rhs_and_update(t_, dt, 0.0, 1.0);
  } else {
    {
      KernelTimes::Scope s(times_, "update");
      Kokkos::deep_copy(fields_.U0, fields_.U);
    }
    rhs_and_update(t_, dt, 0.0, 1.0);
    refresh_primitives(t_ + dt);
    rhs_and_update(t_ + dt, dt, 0.5, 0.5);
  }
  t_ += dt;
  ++step_;
  dt_last_ = dt_free;
  refresh_primitives(t_);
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

Totals Simulation::totals() const { return granhydro::totals(fields_); }

double Simulation::mass_fraction_max(CellQuantity q, double fraction) {
  return mass_fraction_maximum(fields_, q, fraction);
}

void Simulation::set_state(const StateFunction& fn) {
  const Grid& gr = fields_.grid;
  HostArray h("U_set", int(kNCons), gr.NZ(), gr.NY(), gr.NX());
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const PointState s = fn((i + 0.5) * gr.dx, (j + 0.5) * gr.dy, (k + 0.5) * gr.dz);
        const int K = k + gr.gz, J = j + gr.gy, I = i + gr.gx;
        h(IDN, K, J, I) = s.n;
        h(IMX, K, J, I) = s.n * s.u[0];
        h(IMY, K, J, I) = s.n * s.u[1];
        h(IMZ, K, J, I) = s.n * s.u[2];
        h(IEN, K, J, I) = 0.5 * s.n * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]) + 1.5 * s.n * s.T;
      }
  Kokkos::deep_copy(fields_.U, h);
  refresh_primitives(t_);
}

std::vector<double> Simulation::primitive(int var) {
  const Grid& gr = fields_.grid;
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.W);
  std::vector<double> out(gr.cells());
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i)
        out[(long(k) * gr.ny + j) * gr.nx + i] = W(var, k + gr.gz, j + gr.gy, i + gr.gx);
  return out;
}

std::vector<double> Simulation::conserved() const {
  const Grid& gr = fields_.grid;
  auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields_.U);
  std::vector<double> out(kNCons * gr.cells());
  for (int v = 0; v < kNCons; ++v)
    for (int k = 0; k < gr.nz; ++k)
      for (int j = 0; j < gr.ny; ++j)
        for (int i = 0; i < gr.nx; ++i)
          out[((long(v) * gr.nz + k) * gr.ny + j) * gr.nx + i] = U(v, k + gr.gz, j + gr.gy, i + gr.gx);
  return out;
}

void Simulation::restore(const std::vector<double>& u, double t, long step, double dt_last, const Counters& c) {
  const Grid& gr = fields_.grid;
  if (u.size() != size_t(kNCons) * gr.cells())
    throw SolverError("restore: state has " + std::to_string(u.size()) + " values, the grid needs " +
                      std::to_string(kNCons * gr.cells()));
  HostArray h("U_restore", int(kNCons), gr.NZ(), gr.NY(), gr.NX());
  for (int v = 0; v < kNCons; ++v)
    for (int k = 0; k < gr.nz; ++k)
      for (int j = 0; j < gr.ny; ++j)
        for (int i = 0; i < gr.nx; ++i)
          h(v, k + gr.gz, j + gr.gy, i + gr.gx) = u[((long(v) * gr.nz + k) * gr.ny + j) * gr.nx + i];
  Kokkos::deep_copy(fields_.U, h);
  t_ = t;
  step_ = step;
  dt_last_ = dt_last;
  const Counters keep = c;
  refresh_primitives(t_);  // a restored state is never below its floors, so this adds nothing
  counters_ = keep;
}

}  // namespace granhydro
