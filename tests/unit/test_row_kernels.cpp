// The row-pointer kernels of issue 21 (numerics/viscous_flux.cpp, super_time_step.cpp, update.cpp,
// timestep.cpp: row pointers, the active directions and the flux mode as template arguments)
// against the kernels they replaced (reference_kernels.hpp), on the same developed states of a
// shaken layer: every face flux, stage value, conserved value, primitive, limit and sum identical,
// byte for byte. 3D, quasi-2D and a column; both closures; the adiabatic and the inelastic wall;
// the viscous flux added onto the inviscid one and on its own; RKL2 stage 1 and later stages, with
// a floored cell and a non-finite one among them; the update's Euler and RK2 stages with cells it
// must refuse; the cooling with floored cells.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "granhydro/diagnostics/totals.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/mesh/halo_split.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/numerics/super_time_step.hpp"
#include "granhydro/numerics/timestep.hpp"
#include "granhydro/numerics/update.hpp"
#include "reference_kernels.hpp"

namespace {
using namespace granhydro;

struct Case {
  const char* name;
  int nx, ny, nz;
  TransportClosure closure;
  WallThermal thermal;
};

SimConfig layer(const Case& c) {
  SimConfig s;
  // Delta = 0.7 sigma: a spacing of 1 would hide a reordered product with 1/dx
  s.grid = GridConfig{c.nx, c.ny, c.nz, 0.7 * c.nx, 0.7 * c.ny, 0.7 * c.nz, false};
  s.granular.closure = c.closure;
  s.walls.thermal = c.thermal;
  s.walls.slip = WallSlip::no_slip;  // tangential stress at the walls too
  s.init.perturbation = 0.2;
  return s;
}

std::vector<double> host(const Array4& a) {
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  return std::vector<double>(m.data(), m.data() + m.size());
}

void copy(const Array4& to, const Array4& from) { Kokkos::deep_copy(to, from); }

// The arrays a kernel reads and writes, as a second set: the reference runs on these.
Fields twin(const Fields& f) {
  Fields g(f.grid, true, true);  // with the fused stage's W_next
  copy(g.U, f.U);
  copy(g.U0, f.U0);
  copy(g.W, f.W);
  copy(g.Y_prev, f.Y_prev);
  copy(g.M0, f.M0);
  copy(g.flag, f.flag);
  for (int d = 0; d < 3; ++d)
    if (f.grid.active(d)) copy(g.F[d], f.F[d]);
  return g;
}

void expect_same_bytes(const Array4& a, const Array4& b, const std::string& what) {
  const std::vector<double> x = host(a), y = host(b);
  ASSERT_EQ(x.size(), y.size()) << what;
  long differ = 0, first = -1;
  for (std::size_t n = 0; n < x.size(); ++n)
    if (std::memcmp(&x[n], &y[n], sizeof(double)) != 0) {
      if (first < 0) first = long(n);
      ++differ;
    }
  EXPECT_EQ(differ, 0) << what << ": " << differ << " elements differ, the first at " << first << " ("
                       << (first >= 0 ? x[first] : 0) << " against " << (first >= 0 ? y[first] : 0) << ")";
}

template <int D, bool DensityHeat>
void reference_viscous(const Fields& g, const FluxParams& p) {
  const Grid& gr = g.grid;
  const bool walls = D == 2 && p.z_walls;
  const reference::ViscousFlux<D, DensityHeat> k{
      g.W,
      g.F[D],
      gr.faces(D),
      {gr.active(0) ? 1.0 / gr.dx : 0.0, gr.active(1) ? 1.0 / gr.dy : 0.0, gr.active(2) ? 1.0 / gr.dz : 0.0},
      walls ? p.walls.sink : InelasticWall{},
      walls ? WallFaces::of(gr, true) : WallFaces{},
      p.granular,
      p.add_to_inviscid,
      p.walls.pull};
  for_each_cell("reference_viscous_flux", k.faces, k);
}

template <bool DensityHeat>
void reference_viscous(const Fields& g, int d, const FluxParams& p) {
  if (d == 0) reference_viscous<0, DensityHeat>(g, p);
  if (d == 1) reference_viscous<1, DensityHeat>(g, p);
  if (d == 2) reference_viscous<2, DensityHeat>(g, p);
}

template <bool First>
Rkl2StageReport reference_stage(const Fields& g, int s, int j, double tau, double T_floor) {
  const Grid& gr = g.grid;
  const Rkl2Coefficients c = rkl2_coefficients(s, j);
  const reference::Rkl2Stage<First> k{g.U,
                                      g.U0,
                                      g.Y_prev,
                                      g.M0,
                                      g.F[0],
                                      g.F[1],
                                      g.F[2],
                                      g.W,
                                      gr.active(0) ? 1.0 / gr.dx : 0.0,
                                      gr.active(1) ? 1.0 / gr.dy : 0.0,
                                      gr.active(2) ? 1.0 / gr.dz : 0.0,
                                      tau,
                                      c.mu,
                                      c.nu,
                                      c.mu_tilde,
                                      c.gamma_tilde,
                                      T_floor,
                                      gr.cell_volume()};
  Rkl2StageReport r;
  reduce_each_row("reference_rkl2_stage", gr.interior(), row_sums<3>(k), r.inadmissible, r.T_floor_cells,
                  r.energy_added);
  return r;
}

double reference_update(const Fields& g, const StageParams& p) {
  const Grid& gr = g.grid;
  const reference::UpdateStage k{g.U,
                                 g.U0,
                                 g.W,
                                 g.F[0],
                                 g.F[1],
                                 g.F[2],
                                 g.flag,
                                 gr.interior(),
                                 p.dt,
                                 p.a,
                                 p.b,
                                 p.g_eff,
                                 gr.active(0) ? 1.0 / gr.dx : 0.0,
                                 gr.active(1) ? 1.0 / gr.dy : 0.0,
                                 gr.active(2) ? 1.0 / gr.dz : 0.0,
                                 p.collisional_loss,
                                 p.centred_work};
  return sum_each_cell("reference_update_stage", k.box, k);
}

StepLimits reference_limits(const Fields& g, bool transport, bool loss, bool split) {
  const Grid& gr = g.grid;
  const double ix = gr.active(0) ? 1.0 / gr.dx : 0.0, iy = gr.active(1) ? 1.0 / gr.dy : 0.0,
               iz = gr.active(2) ? 1.0 / gr.dz : 0.0;
  const reference::Limits k{g.W, ix, iy, iz, ix * ix + iy * iy + iz * iz, transport, loss, split};
  StepLimits s;
  double rx = 0, ry = 0, rz = 0;
  reduce_each_flat_cell("reference_step_limits", gr.interior(), k, Kokkos::Min<double>(s.acoustic),
                        Kokkos::Min<double>(s.viscous), Kokkos::Min<double>(s.thermal), Kokkos::Min<double>(s.cooling),
                        Kokkos::Max<double>(rx), Kokkos::Max<double>(ry), Kokkos::Max<double>(rz));
  s.rate[0] = rx;
  s.rate[1] = ry;
  s.rate[2] = rz;
  s.positivity = 1.0 / (rx + ry + rz);
  return s;
}

Rkl2StageReport reference_cooling(const Fields& g, double tau, double T_floor) {
  const reference::Cooling k{g.U, g.W, tau, T_floor, g.grid.cell_volume()};
  Rkl2StageReport r;
  reduce_each_row("reference_cooling", g.grid.interior(), row_sums<3>(k), r.T_floor_cells, r.energy_added,
                  r.inadmissible);
  return r;
}

bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// One interior cell's conserved variable set to a value (host round trip; tests only).
void set_cell(const Array4& U, int v, int k, int j, int i, double value) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), U);
  h(v, k, j, i) = value;
  Kokkos::deep_copy(U, h);
}

// The layer of c after it has fallen onto the plate and been kicked (every gradient nonzero), with
// three different states for Y_{j-1} (U), Y_0 (U0) and Y_{j-2} (Y_prev).
void develop_three_states(Simulation& sim) {
  const Fields& f = sim.fields();
  sim.advance_steps(40);
  copy(f.U0, f.U);
  sim.advance_steps(1);
  copy(f.Y_prev, f.U);
  sim.advance_steps(1);
}

// The flux parameters of sim's run at its time, with walls.
FluxParams flux_params(const Simulation& sim) {
  const SimConfig& cfg = sim.config();
  return FluxParams{cfg.granular, cfg.numerics.limiter,         cfg.numerics.riemann, WallRules::of(cfg.walls, true),
                    true,         sim.plate().g_eff(sim.time())};
}

class RowKernels : public ::testing::TestWithParam<Case> {};

TEST_P(RowKernels, MatchTheCellByCellKernelsByteForByte) {
  const Case c = GetParam();
  Simulation sim(layer(c));
  develop_three_states(sim);
  const Fields& f = sim.fields();
  const Grid& gr = f.grid;
  const SimConfig& cfg = sim.config();
  FluxParams p = flux_params(sim);
  const bool dufour = Granular(cfg.granular).has_density_heat_flux();

  for (const bool add : {true, false}) {
    p.add_to_inviscid = add;
    for (int d = 0; d < 3; ++d) {
      if (!gr.active(d)) continue;
      inviscid_flux(f, d, p);  // a realistic flux to add onto (and, at the walls, the bound of the clip)
      const Fields g = twin(f);
      viscous_flux(f, d, p);
      if (dufour)
        reference_viscous<true>(g, d, p);
      else
        reference_viscous<false>(g, d, p);
      expect_same_bytes(f.F[d], g.F[d], std::string("viscous flux along ") + char('x' + d) + (add ? ", added" : ""));
    }
  }
  // The wall forces from their face sums left in device memory (driver/split_step.cpp) are
  // wall_forces's, bit for bit.
  {
    Kokkos::View<double*, ExecSpace::memory_space> left("wall_sums", kWallFluxSums);
    wall_flux_sums(f, DeviceSums<>(left.data(), kWallFluxSums));
    const auto l = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), left);
    const WallForces w = wall_forces(f), v = wall_forces_of(gr, l.data());
    EXPECT_NE(w.plate, 0.0) << "the test needs a wall flux";
    EXPECT_EQ(std::memcmp(&w, &v, sizeof w), 0) << w.plate << " " << v.plate << ", " << w.ceiling << " " << v.ceiling;
  }
  // The stages read the last fluxes (the parabolic sub-step's: add = false).
  // A cell at rest with no internal energy (the floor), and one with a non-finite momentum.
  const int k0 = gr.gz + gr.nz / 2, j0 = gr.gy, i0 = gr.gx;
  // In Y_{j-1} (U) and, for stage 1, which reads Y_{j-1} = Y_0 from U0, there too.
  for (const Array4& Y : {f.U, f.U0}) {
    set_cell(Y, IEN, k0, j0, i0, 0.0);
    set_cell(Y, IMX, k0 + 1, j0, i0, 0.0 / 0.0);
  }
  const double tau = 0.5 * sim.last_dt(), T_floor = cfg.floors.T_floor;
  const int s = 9;
  Kokkos::View<double*, ExecSpace::memory_space> left("stage_sums", kRkl2StageSums);
  for (const int j : {1, 2, 6}) {
    const Fields g = twin(f), h = twin(f);
    // The contract (super_time_step.hpp): stages 1 and 2 read Y_0 from U0; the reference reads it
    // where the arrays of the old protocol held copies of it.
    if (j == 1) copy(g.U, g.U0);
    if (j == 2) copy(g.Y_prev, g.U0);
    // the same stage with its report left in device memory (driver/split_step.cpp)
    rkl2_stage(h, s, j, tau, T_floor, DeviceSums<>(left.data(), kRkl2StageSums));
    const auto l = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), left);
    const Rkl2StageReport a = rkl2_stage(f, s, j, tau, T_floor);
    const Rkl2StageReport b =
        j == 1 ? reference_stage<true>(g, s, j, tau, T_floor) : reference_stage<false>(g, s, j, tau, T_floor);
    const std::string at = "stage " + std::to_string(j);
    expect_same_bytes(f.Y_prev, g.Y_prev, at + ": Y_j");
    expect_same_bytes(f.W, g.W, at + ": primitives");
    expect_same_bytes(f.M0, g.M0, at + ": M(Y_0)");
    EXPECT_EQ(a.inadmissible, 1.0) << at;
    EXPECT_EQ(a.inadmissible, b.inadmissible) << at;
    EXPECT_GE(a.T_floor_cells, 1.0) << at;
    EXPECT_EQ(a.T_floor_cells, b.T_floor_cells) << at;
    EXPECT_EQ(std::memcmp(&a.energy_added, &b.energy_added, sizeof(double)), 0) << at;
    expect_same_bytes(h.Y_prev, f.Y_prev, at + ", report left on the device: Y_j");
    expect_same_bytes(h.W, f.W, at + ", report left on the device: primitives");
    EXPECT_EQ(std::memcmp(l.data(), &a, sizeof a), 0)
        << at << ": report left on the device " << l(0) << " " << l(1) << " " << l(2);
  }
}

// The interior cells of two arrays of one grid (a kernel that writes only those).
void expect_same_interior(const Array4& a, const Array4& b, const Grid& gr, const std::string& what) {
  const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  const auto y = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  long differ = 0;
  std::string first;
  for (int v = 0; v < int(a.extent(0)); ++v)
    for (int k = gr.gz; k < gr.gz + gr.nz; ++k)
      for (int j = gr.gy; j < gr.gy + gr.ny; ++j)
        for (int i = gr.gx; i < gr.gx + gr.nx; ++i)
          if (std::memcmp(&x(v, k, j, i), &y(v, k, j, i), sizeof(double)) != 0) {
            if (differ++ == 0)
              first = std::to_string(v) + " at " + std::to_string(k) + "," + std::to_string(j) + "," +
                      std::to_string(i) + ": " + std::to_string(x(v, k, j, i)) + " against " +
                      std::to_string(y(v, k, j, i));
          }
  EXPECT_EQ(differ, 0) << what << ": " << differ << " differ, the first variable " << first;
}

// The fused stage (numerics/parabolic_stage.cpp) against the split pair it replaces in the driver
// (viscous_flux on every face, then rkl2_stage), on the same developed state with a floored and a
// non-finite cell: Y_j, W(Y_j), M(Y_0) and the report, bit for bit; on the whole interior in one
// box, and on the boxes a decomposed run splits it into (mesh/halo_split.hpp), each with its own
// report; by the host's rows and by the device path, one cell per index.
TEST_P(RowKernels, FusedStageIsTheSplitPairBitForBit) {
  const Case c = GetParam();
  Simulation sim(layer(c));
  develop_three_states(sim);
  const Fields& f = sim.fields();
  const Grid& gr = f.grid;
  const SimConfig& cfg = sim.config();
  FluxParams p = flux_params(sim);
  p.add_to_inviscid = false;
  const int k0 = gr.gz + gr.nz / 2, j0 = gr.gy, i0 = gr.gx;
  for (const Array4& Y : {f.U, f.U0}) {
    set_cell(Y, IEN, k0, j0, i0, 0.0);
    set_cell(Y, IMX, k0 + 1, j0, i0, 0.0 / 0.0);
  }
  const double tau = 0.5 * sim.last_dt(), T_floor = cfg.floors.T_floor;
  const int s = 9;
  Kokkos::View<double*, ExecSpace::memory_space> left("stage_sums", 5 * kRkl2StageSums);
  for (const bool split : {false, true})
    for (const int j : {1, 2, 6}) {
      inviscid_wall_flux(f, p);  // the wall rule's bound, as the driver computes it first
      const Fields g = twin(f);
      Fields h = twin(f);
      // split: every face into F, then the stage
      for (int d = 0; d < 3; ++d)
        if (gr.active(d)) viscous_flux(g, d, p);
      const Rkl2StageReport a = rkl2_stage(g, s, j, tau, T_floor);
      // fused: the wall faces only into F (the driver's wall rows), then the fused stage
      if (gr.active(2))
        for (const int kf : {gr.gz, gr.gz + gr.nz}) {
          Box b = gr.faces(2);
          b.k0 = kf;
          b.nk = 1;
          viscous_flux(h, 2, p, b);
        }
      Box boxes[5] = {gr.interior()};
      int n = 1;
      if (split) {
        const HaloSplit hs = split_by_halo(gr.interior(), gr, true, true);
        boxes[0] = hs.inner;
        for (int r = 0; r < hs.rims; ++r) boxes[n++] = hs.rim[r];
      }
      Kokkos::deep_copy(left, 0.0);
      rkl2_begin_primitives(h);  // n and dufour into W_next, as the driver does once a half step
      for (int b = 0; b < n; ++b)
        parabolic_stage(h, p, s, j, tau, T_floor, boxes[b],
                        DeviceSums<>(left.data() + b * kRkl2StageSums, kRkl2StageSums));
      const auto l = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), left);
      double sums[kRkl2StageSums] = {};
      for (int b = 0; b < n; ++b)
        for (std::size_t q = 0; q < kRkl2StageSums; ++q) sums[q] += l(b * kRkl2StageSums + q);
      const std::string at = "stage " + std::to_string(j) + (split ? ", split boxes" : "");
      expect_same_interior(h.Y_prev, g.Y_prev, gr, at + ": Y_j");
      expect_same_interior(h.W_next, g.W, gr, at + ": primitives");
      if (j == 1) expect_same_interior(h.M0, g.M0, gr, at + ": M(Y_0)");
      EXPECT_EQ(a.inadmissible, 1.0) << at;
      EXPECT_GE(a.T_floor_cells, 1.0) << at;
      EXPECT_EQ(sums[0], a.inadmissible) << at;
      EXPECT_EQ(sums[1], a.T_floor_cells) << at;
      if (split)  // the boxes' energies added in another order
        EXPECT_NEAR(sums[2], a.energy_added, 1e-12 * std::abs(a.energy_added)) << at;
      else
        EXPECT_TRUE(same_bytes(sums[2], a.energy_added)) << at << ": " << sums[2] << " against " << a.energy_added;
      // the fused stage reads W and leaves it as it was
      expect_same_bytes(h.W, f.W, at + ": W(Y_{j-1}) untouched");
      // its device path (one cell per index, every face of the cell), here on the host
      const Fields d = twin(f);
      if (gr.active(2)) copy(d.F[2], h.F[2]);  // the wall rows
      Kokkos::deep_copy(left, 0.0);
      rkl2_begin_primitives(d);
      for (int b = 0; b < n; ++b)
        parabolic_stage(d, p, s, j, tau, T_floor, boxes[b],
                        DeviceSums<>(left.data() + b * kRkl2StageSums, kRkl2StageSums), true);
      const auto ld = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), left);
      expect_same_interior(d.Y_prev, g.Y_prev, gr, at + ", cell by cell: Y_j");
      expect_same_interior(d.W_next, g.W, gr, at + ", cell by cell: primitives");
      if (j == 1) expect_same_interior(d.M0, g.M0, gr, at + ", cell by cell: M(Y_0)");
      double cells_sums[kRkl2StageSums] = {};
      for (int b = 0; b < n; ++b)
        for (std::size_t q = 0; q < kRkl2StageSums; ++q) cells_sums[q] += ld(b * kRkl2StageSums + q);
      EXPECT_EQ(cells_sums[0], a.inadmissible) << at << ", cell by cell";
      EXPECT_EQ(cells_sums[1], a.T_floor_cells) << at << ", cell by cell";
      EXPECT_NEAR(cells_sums[2], a.energy_added, 1e-12 * std::abs(a.energy_added)) << at << ", cell by cell";
    }
}

// The update stage (every integrator's), the step limits (both forms) and the exact cooling on the
// same states, with the fluxes of an unsplit stage.
TEST_P(RowKernels, UpdateLimitsAndCoolingMatchTheCellByCellKernelsByteForByte) {
  const Case c = GetParam();
  Simulation sim(layer(c));
  sim.advance_steps(40);
  const Fields& f = sim.fields();
  const Grid& gr = f.grid;
  copy(f.U0, f.U);
  sim.advance_steps(1);
  const SimConfig& cfg = sim.config();
  const FluxParams p = flux_params(sim);
  for (int d = 0; d < 3; ++d)
    if (gr.active(d)) {
      inviscid_flux(f, d, p);
      viscous_flux(f, d, p);
    }
  // dt 0.05 of a step: every cell admissible; 2000 steps: many refused.
  for (const double steps : {0.05, 2000.0})
    for (const bool rk2 : {false, true})
      for (const bool centred : {false, true}) {
        const StageParams sp{steps * sim.last_dt(), rk2 ? 0.5 : 0.0, rk2 ? 0.5 : 1.0, p.g_eff, !centred, centred};
        const Fields g = twin(f);
        const Fields h = twin(f);  // the new kernel runs on a copy, so that f stays the input of every case
        const double a = update_stage(h, sp), b = reference_update(g, sp);
        const std::string at =
            "update, dt " + std::to_string(sp.dt) + (rk2 ? ", rk2" : ", euler") + (centred ? ", centred" : "");
        expect_same_bytes(h.U, g.U, at + ": U");
        expect_same_bytes(h.flag, g.flag, at + ": flags");
        EXPECT_EQ(a, b) << at;
        if (steps > 1.0) {
          EXPECT_GT(a, 0.0) << at << ": the case must refuse some cells";
        }
      }
  // The limits, and on one thread the same with NaNs in the sound speed and viscosity of a middle
  // cell and of the last one: a minimum's NaN depends on the order the cells are folded in (dmin
  // keeps the later operand when either is NaN: the last cell's NaN survives a fold in the cells'
  // order only), so the rows must fold in that order. On several threads the result depends on
  // how the cells are split between them, which differs between rows and flat cells.
  const Fields nan_state = twin(f);
  {
    auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nan_state.W);
    const int middle[3] = {gr.gz + gr.nz / 2, gr.gy + gr.ny / 2, gr.gx + gr.nx / 3};
    const int last[3] = {gr.gz + gr.nz - 1, gr.gy + gr.ny - 1, gr.gx + gr.nx - 1};
    for (const int* at : {middle, last})
      for (const int v : {int(PC), int(PMU)}) W(v, at[0], at[1], at[2]) = std::numeric_limits<double>::quiet_NaN();
    Kokkos::deep_copy(nan_state.W, W);
  }
  std::vector<const Fields*> states{&f};
  if (ExecSpace().concurrency() == 1) states.push_back(&nan_state);
  for (const Fields* state : states)
    for (const bool transport : {false, true})
      for (const bool split : {false, true}) {
        const StepLimits a = step_limits(*state, transport, true, split);
        const StepLimits b = reference_limits(*state, transport, true, split);
        const double x[] = {a.acoustic, a.viscous, a.thermal, a.cooling, a.rate[0], a.rate[1], a.rate[2], a.positivity};
        const double y[] = {b.acoustic, b.viscous, b.thermal, b.cooling, b.rate[0], b.rate[1], b.rate[2], b.positivity};
        const char* which = state == &f ? "" : " (a NaN cell)";
        for (int q = 0; q < 8; ++q)
          EXPECT_TRUE(same_bytes(x[q], y[q])) << "limit " << q << which << ": " << x[q] << " against " << y[q];
      }
  // A step's cooling, and one so long that cold cells reach the floor.
  for (const double tau : {0.5 * sim.last_dt(), 1e4}) {
    const Fields g = twin(f);
    const Fields h = twin(f);
    const Rkl2StageReport a = collisional_cooling(h, tau, cfg.floors.T_floor);
    const Rkl2StageReport b = reference_cooling(g, tau, cfg.floors.T_floor);
    const std::string at = "cooling over " + std::to_string(tau);
    expect_same_bytes(h.U, g.U, at + ": U");
    expect_same_bytes(h.W, g.W, at + ": primitives");
    EXPECT_EQ(a.T_floor_cells, b.T_floor_cells) << at;
    EXPECT_TRUE(same_bytes(a.energy_added, b.energy_added)) << at;
    if (tau > 1.0) {
      EXPECT_GT(a.T_floor_cells, 0.0) << at << ": the case must floor some cells";
    }
  }
}

// The primitives' host rows, which take the cells that need only the density floor in their
// vectorised loops (issue 21), against the cell-by-cell kernel on the same conserved state: U (the
// floors written back), W and every count and sum, byte for byte. The state has the dilute gas of
// a developed layer (cells below the floor each pass), plus cells set below the floor, one also
// below the temperature floor after it, one past the cap and one non-finite.
TEST_P(RowKernels, PrimitivesFloorTheDensityAsTheCellByCellKernelByteForByte) {
  const Case c = GetParam();
  Simulation sim(layer(c));
  sim.advance_steps(40);
  const Fields& f = sim.fields();
  const Grid& gr = f.grid;
  const SimConfig& cfg = sim.config();
  const Granular g(cfg.granular);
  const double n_floor = g.number_density(cfg.floors.nu_floor);
  const int k0 = gr.gz + gr.nz - 2, j0 = gr.gy, i0 = gr.gx;
  {  // the top row a gas below the floor (u = 0.3, T = 0.5), each cell's density another fraction of it
    auto U = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.U);
    for (int j = gr.gy; j < gr.gy + gr.ny; ++j)
      for (int i = gr.gx; i < gr.gx + gr.nx; ++i) {
        const double n = (0.2 + 0.7 * (i - gr.gx) / gr.nx) * n_floor;
        U(IDN, k0 + 1, j, i) = n;
        U(IMX, k0 + 1, j, i) = 0.3 * n;
        U(IMY, k0 + 1, j, i) = -0.3 * n;
        U(IMZ, k0 + 1, j, i) = 0.3 * n;
        U(IEN, k0 + 1, j, i) = 0.5 * n * 0.27 + 1.5 * n * 0.5;
      }
    Kokkos::deep_copy(f.U, U);
  }
  set_cell(f.U, IDN, k0, j0, i0, 0.3 * n_floor);
  set_cell(f.U, IDN, k0 - 1, j0, i0, 0.9 * n_floor);
  for (const int v : {IMX, IMY, IMZ}) set_cell(f.U, v, k0 - 1, j0, i0, 0.0);
  set_cell(f.U, IEN, k0 - 1, j0, i0, 1e-30);                // below the temperature floor once lifted too
  const double n_cap = g.number_density(0.999 * g.nu_max);  // past the cap, at rest with T = 1
  set_cell(f.U, IDN, gr.gz, j0, i0, n_cap);
  for (const int v : {IMX, IMY, IMZ}) set_cell(f.U, v, gr.gz, j0, i0, 0.0);
  set_cell(f.U, IEN, gr.gz, j0, i0, 1.5 * n_cap);
  // Then the same with a non-finite cell too (the energy's sum is NaN then: not compared).
  for (const bool nan : {false, true}) {
    if (nan) set_cell(f.U, IMY, gr.gz + 1, j0, i0, 0.0 / 0.0);
    const Fields h = twin(f), r = twin(f);
    const FloorReport a = compute_primitives(h, g, cfg.floors);
    FloorReport b;
    with_closure(g.closure, [&](auto closure) {
      const reference::ConsToPrim<decltype(closure)> k{r.U, r.W, g, n_floor, cfg.floors.T_floor, gr.cell_volume()};
      reduce_each_row("reference_primitives", gr.interior(), row_sums<6>(k), b.nu_floor_cells, b.mass_added,
                      b.T_floor_cells, b.energy_added, b.cap_cells, b.bad_cells);
      return 0;
    });
    const std::string at = nan ? "with a non-finite cell: " : "";
    expect_same_interior(h.U, r.U, gr, at + "primitives: U");
    expect_same_interior(h.W, r.W, gr, at + "primitives: W");
    EXPECT_GE(a.nu_floor_cells, 2.0 + gr.nx * gr.ny) << at;
    EXPECT_EQ(a.nu_floor_cells, b.nu_floor_cells) << at;
    EXPECT_GE(a.T_floor_cells, 1.0) << at;
    EXPECT_EQ(a.T_floor_cells, b.T_floor_cells) << at;
    EXPECT_GE(a.cap_cells, 1.0) << at;
    EXPECT_EQ(a.cap_cells, b.cap_cells) << at;
    EXPECT_EQ(a.bad_cells, nan ? 1.0 : 0.0) << at;
    EXPECT_EQ(a.bad_cells, b.bad_cells) << at;
    EXPECT_TRUE(same_bytes(a.mass_added, b.mass_added)) << at << a.mass_added << " against " << b.mass_added;
    if (!nan) {
      EXPECT_TRUE(same_bytes(a.energy_added, b.energy_added)) << a.energy_added << " against " << b.energy_added;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Layers, RowKernels,
    ::testing::Values(Case{"box3d", 12, 6, 24, TransportClosure::jenkins_richman, WallThermal::adiabatic},
                      Case{"slice", 40, 1, 24, TransportClosure::jenkins_richman, WallThermal::inelastic},
                      Case{"column", 1, 1, 40, TransportClosure::jenkins_richman, WallThermal::adiabatic},
                      Case{"slice_garzo_dufty", 40, 1, 24, TransportClosure::garzo_dufty, WallThermal::inelastic},
                      Case{"box3d_garzo_dufty", 12, 6, 24, TransportClosure::garzo_dufty, WallThermal::adiabatic},
                      // the host walks' edges (parabolic_stage.cpp, loops.hpp): two chunks of a
                      // row (128 + 2 cells with y, 512 + 2 without), two or more blocks of j rows
                      // (17 + 16 on one thread), a block of one k row (8 + 1)
                      Case{"box3d_blocks", 130, 33, 9, TransportClosure::jenkins_richman, WallThermal::inelastic},
                      Case{"slice_blocks", 514, 1, 9, TransportClosure::jenkins_richman, WallThermal::adiabatic}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
