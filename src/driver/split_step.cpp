// The split step of RKL2 super-time-stepping (numerics/super_time_step.hpp):
// C(dt/2) P(dt/2) H(dt) P(dt/2) C(dt/2), symmetric, so second order (Strang).
#include <cmath>
#include <iterator>
#include <vector>

#include "granhydro/diagnostics/totals.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/numerics/flux.hpp"
#include "granhydro/numerics/super_time_step.hpp"

namespace granhydro {

bool Simulation::try_split_step(double dt, Counters& tally) {
  const double half = 0.5 * dt;
  double plate_p = 0, ceiling_p = 0, plate_h = 0, ceiling_h = 0;
  int stages = 0;
  collisional_cooling_substep(t_, half, tally, true);
  if (!parabolic_substep(t_, half, true, tally, plate_p, ceiling_p, stages)) return false;
  if (!hyperbolic_step(dt, tally, plate_h, ceiling_h)) return false;
  refresh_primitives(t_ + dt, tally, 1.0);
  if (!parabolic_substep(t_ + dt, half, false, tally, plate_p, ceiling_p, stages)) return false;
  collisional_cooling_substep(t_ + dt, half, tally, false);  // step() recomputes W and its ghosts
  // Force = impulse / dt: each parabolic half step covers dt/2 of it.
  diag_.plate_force = plate_h + 0.5 * plate_p;
  diag_.ceiling_force = ceiling_h + 0.5 * ceiling_p;
  info_.sts_stages = stages;
  return true;
}

void Simulation::collisional_cooling_substep(double t, double tau, Counters& tally, bool ghosts) {
  if (!cfg_.numerics.collisional_loss) return;
  Rkl2StageReport r;
  {
    KernelTimes::Scope s(times_, "cooling");
    r = collisional_cooling(fields_, tau, cfg_.floors.T_floor);
  }
  reduce_over_ranks(kStageReportSums, r, &Communicator::sum, comm_);
  // Cooling keeps T > 0; a cell it takes below the floor is raised to it, counted.
  feed(tally, r, kStageFeeds, 1.0);
  if (ghosts) fill_ghosts(t);
}

bool Simulation::parabolic_substep(double t, double tau, bool first_half, Counters& tally, double& plate,
                                   double& ceiling, int& stages) {
  const NumericsConfig& nc = cfg_.numerics;
  // The stage count from this state's own limit (the second half step starts from the
  // hyperbolic step's result, which may be stiffer than the state dt was chosen from). The first
  // half step starts from the state dt was chosen from, cooled: its limits (from the hotter state)
  // are the safer ones.
  StepLimits lim = limits_;
  if (!first_half) {
    KernelTimes::Scope s(times_, "step_limits");
    lim = limits_over_ranks(step_limits(fields_, true, false, true));
  }
  const double dt_euler = nc.cfl_diffusive * std::fmin(lim.viscous, lim.thermal);
  const int s = nc.sts_fixed_stages > 0 ? nc.sts_fixed_stages : rkl2_stages(tau / dt_euler);
  stages += s;
  rkl2_begin(fields_);  // Y_0 into U0, by a swap
  if (fused_stage_) {
    KernelTimes::Scope sc(times_, "rkl2_stage");
    rkl2_begin_primitives(fields_);  // n and dufour, which the stages keep, into W_next
  }
  const double g_eff = plate_.gravity(t);
  const bool z_walls = !cfg_.grid.periodic_z;
  FluxParams fp{cfg_.granular, nc.limiter, nc.riemann, WallRules::of(cfg_.walls, z_walls), z_walls, g_eff};
  fp.add_to_inviscid = false;
  const bool walls = !cfg_.grid.periodic_z && fields_.grid.active(2);
  // Each stage leaves its sums (the wall's flux sums, then the report of each box of cells it ran
  // on) in a row of stage_sums_; the host reads them once, at the half step's end: one wait and
  // one reduction over the ranks a half step, not one a stage, and on a GPU the stages queue without
  // a fence (timed unfenced: their time falls on the read). A stage that left a cell unwritten does
  // not stop the later ones; the step is retaken all the same, and what they did is discarded with
  // it.
  constexpr std::size_t kReport = kRkl2StageSums, kBoxes = 5, kRow = kWallFluxSums + kBoxes * kReport;
  static_assert(kReport == std::size(kStageReportSums) && kWallFluxSums == std::size(kWallForceSums));
  if (stage_sums_.extent(0) < size_t(s) * kRow) {
    stage_sums_ = StageSums("stage_sums", size_t(s) * kRow);
    stage_sums_host_ = Kokkos::create_mirror_view(stage_sums_);
  }
  auto row = [&](int j, std::size_t at, std::size_t n) {
    return DeviceSums<>(stage_sums_.data() + (j - 1) * kRow + at, n);
  };
  const WallFaces wall_faces = WallFaces::of(fields_.grid, walls);
  auto wall_rows = [&](const Box& faces) {  // the plate's and the ceiling's faces of these columns
    KernelTimes::Scope sc(times_, "viscous_flux");
    for (const int kf : {wall_faces.plate, wall_faces.ceiling}) {
      Box b = faces;
      b.k0 = kf;
      b.nk = 1;
      if (b.size() > 0) viscous_flux(fields_, 2, fp, b);
    }
  };
  std::vector<int> ran(std::size_t(s), 0);  // per stage, a bit for each box of cells it ran on
  // Stage j fused (numerics/parabolic_stage.cpp): one kernel on the cells that read no ghost in
  // flight, then, once the messages have landed, on the rest; only the wall faces go through F[2]
  // first, with their rules. W(Y_j) goes into W_next.
  auto fused_stage = [&](int j) {
    const FaceBoxes cells = ghosts_.cell_boxes();
    FaceBoxes z;
    if (walls) {
      z = ghosts_.face_boxes(2);
      {
        KernelTimes::Scope sc(times_, "viscous_flux");
        inviscid_wall_flux(fields_, fp);
      }
      wall_rows(z.early);
    }
    auto stage = [&](const Box& b, int box) {
      KernelTimes::Scope sc(times_, "rkl2_stage");
      ran[std::size_t(j - 1)] |= 1 << box;
      parabolic_stage(fields_, fp, s, j, tau, cfg_.floors.T_floor, b, row(j, kWallFluxSums + box * kReport, kReport));
    };
    if (cells.early.size() > 0) stage(cells.early, 0);
    finish_ghosts();
    if (walls) {
      for (int r = 0; r < z.lates; ++r) wall_rows(z.late[r]);
      KernelTimes::Scope sc(times_, "diagnostics");  // this stage's wall faces
      wall_flux_sums(fields_, row(j, 0, kWallFluxSums));
    }
    for (int r = 0; r < cells.lates; ++r) stage(cells.late[r], 1 + r);
  };
  // Stage j split: every face's viscous flux into F (the early faces while messages travel), then
  // the stage reads them back; W(Y_j) is W(Y_{j-1}) rescaled in place.
  auto split_stage = [&](int j) {
    if (walls) {
      KernelTimes::Scope sc(times_, "viscous_flux");
      inviscid_wall_flux(fields_, fp);
    }
    each_face_box([&](int d, const Box& faces) {
      KernelTimes::Scope sc(times_, "viscous_flux");
      viscous_flux(fields_, d, fp, faces);
    });
    if (walls) {  // this stage's fluxes (the stage below leaves them as they are)
      KernelTimes::Scope sc(times_, "diagnostics");
      wall_flux_sums(fields_, row(j, 0, kWallFluxSums));
    }
    KernelTimes::Scope sc(times_, "rkl2_stage");
    ran[std::size_t(j - 1)] = 1;
    rkl2_stage(fields_, s, j, tau, cfg_.floors.T_floor, row(j, kWallFluxSums, kReport));
  };
  {
    KernelTimes::Unfenced queue(times_);
    for (int j = 1; j <= s; ++j) {
      if (fused_stage_) {
        fused_stage(j);
        rkl2_rotate_primitives(fields_);
      } else {
        split_stage(j);
      }
      rkl2_rotate(fields_);
      // The next stage lands them. The second half step's last stage is followed by the cooling,
      // which reads each cell's own W, and then by step()'s primitives, which fill every ghost
      // afresh: its fill would go unread. Within the half step only the stage's variables
      // (kParabolicPrims) change or are read through a ghost: n and dufour keep the ghosts of
      // the fill before the half step (the cooling's, or the primitives' after H), gamma's are
      // read by no kernel, and the hyperbolic step after the first half reads n's, which are
      // still right. The fused stage's W after its first stage is the array W_next was, which
      // rkl2_begin_primitives gave W's n and dufour, ghosts included.
      if (first_half || j < s) begin_ghosts(t, kParabolicPrims);
    }
  }
  {
    KernelTimes::Scope sc(times_, "rkl2_stage");
    Kokkos::deep_copy(stage_sums_host_, stage_sums_);  // the half step's one wait
  }
  finish_ghosts();
  double* sums = stage_sums_host_.data();
  comm_.sum(sums, s * int(kRow));  // every rank retakes the step together
  Rkl2Combination plate_sum(s), ceiling_sum(s);
  for (int j = 1; j <= s; ++j) {
    const double* at = sums + (j - 1) * kRow;
    double report[kReport] = {};  // the boxes' reports added in order (one box: its report itself)
    for (std::size_t box = 0; box < kBoxes; ++box)
      if ((ran[std::size_t(j - 1)] >> box & 1) != 0)
        for (std::size_t q = 0; q < kReport; ++q) report[q] += at[kWallFluxSums + box * kReport + q];
    Rkl2StageReport r;
    unpack(kStageReportSums, r, report);
    if (r.inadmissible > 0) return false;
    if (walls) {
      const WallForces f = wall_forces_of(fields_.grid, at);
      plate_sum.add(j, f.plate);
      ceiling_sum.add(j, f.ceiling);
    }
    // A floor raised in Y_j reaches Y_s with the weight the remaining stages give Y_j.
    feed(tally, r, kStageFeeds, rkl2_survival(s, j));
  }
  plate += plate_sum.value();
  ceiling += ceiling_sum.value();
  return true;
}

}  // namespace granhydro
