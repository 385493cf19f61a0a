// The domain decomposition (parallel/, boundary/block_halo, the driver's reductions), run under
// mpirun with 1-4 ranks: a decomposed run's state is the serial run's, bit for bit, for every
// layout of the ranks that fits the grid, in 3D and quasi-2D, through the positivity fallback,
// the floors and RKL2; a checkpoint written by the decomposed run restarts on fewer ranks and
// continues bit for bit. The serial reference runs on every rank, on its own (one-rank
// communicator), so each rank compares against it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "granhydro/diagnostics/snapshot_fields.hpp"
#include "granhydro/driver/simulation.hpp"
#include "granhydro/io/checkpoint.hpp"
#include "granhydro/io/snapshot.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"

namespace granhydro {
namespace {

// --- the decomposition's arithmetic (host) ---

TEST(Decomposition, BlocksTileTheGridAndDifferByAtMostOneCell) {
  for (int rx : {1, 2, 3, 5})
    for (int ry : {1, 2, 4}) {
      const int nx = 23, ny = 17;
      std::vector<int> covered(nx * ny, 0);
      Decomposition d = Decomposition::choose(rx * ry, 0, nx, ny, rx, ry);
      for (int r = 0; r < d.size(); ++r) {
        const Block b = d.block_of(r, nx, ny);
        EXPECT_TRUE(b.nx == nx / rx || b.nx == nx / rx + 1);
        EXPECT_TRUE(b.ny == ny / ry || b.ny == ny / ry + 1);
        for (int j = 0; j < b.ny; ++j)
          for (int i = 0; i < b.nx; ++i) ++covered[(b.oy + j) * nx + b.ox + i];
        EXPECT_EQ(d.rank_at(r % rx, r / rx), r);
      }
      for (int c : covered) ASSERT_EQ(c, 1) << rx << " x " << ry;
    }
}

TEST(Decomposition, ChoosesTheSquarestBlocksAndWrapsPeriodically) {
  EXPECT_EQ(Decomposition::choose(16, 0, 64, 64).ranks_x, 4);
  EXPECT_EQ(Decomposition::choose(4, 0, 64, 64).ranks_x, 4);  // 4 x 1 and 2 x 2 tie: x is cut
  EXPECT_EQ(Decomposition::choose(4, 0, 256, 8).ranks_x, 4);  // thin in y: cut x only
  EXPECT_EQ(Decomposition::choose(9, 0, 90, 90).ranks_x, 3);
  const Decomposition q2d = Decomposition::choose(3, 1, 30, 1);  // quasi-2D: y is never cut
  EXPECT_EQ(q2d.ranks_x, 3);
  EXPECT_EQ(q2d.rank_at(-1, 0), 2);
  EXPECT_EQ(q2d.rank_at(3, 0), 0);
}

TEST(Decomposition, RefusesLayoutsThatDoNotFitNamingWhy) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { Decomposition::choose(4, 0, 16, 1, 0, 2); }).find("grid.ny = 1"), std::string::npos);
  EXPECT_NE(message([] { Decomposition::choose(4, 0, 6, 1); }).find("ghost width"), std::string::npos);
  EXPECT_NE(message([] { Decomposition::choose(4, 0, 16, 16, 3, 0); }).find("does not divide"), std::string::npos);
  EXPECT_NE(message([] { Decomposition::choose(4, 0, 16, 16, 2, 3); }).find("is not the 4 ranks"), std::string::npos);
}

// --- decomposed runs against the serial one ---

SimConfig shaken(int nx, int ny, int nz, double Gamma) {
  SimConfig c;
  c.grid = GridConfig{nx, ny, nz, double(nx), double(ny), double(nz), false};
  c.drive.Gamma = Gamma;
  c.drive.fstar = 0.25;
  c.drive.H = 5.4;
  c.granular.e = 0.7;
  c.init.perturbation = 0.05;
  c.init.seed = 11;
  return c;
}

struct Layout {
  int rx, ry;
};

// Every factor pair of the world's ranks that fits the grid, but on 4 ranks the 2 x 2 layout alone
// where it fits. That is the one layout fewer ranks cannot give (blocks with diagonal neighbours,
// whose corner ghosts come through an edge neighbour); 4 x 1 and 1 x 4 add nothing that 3 x 1 and
// 1 x 3 do not test (a block with two different neighbours along one axis), and cost CI a minute
// on 4 ranks oversubscribed on 2 cores. A quasi-2D grid (ny = 1) keeps its 4 x 1.
std::vector<Layout> layouts(const Communicator& world, const SimConfig& c) {
  std::vector<Layout> out;
  for (int rx = 1; rx <= world.size(); ++rx) {
    if (world.size() % rx != 0) continue;
    try {
      Decomposition::choose(world.size(), world.rank(), c.grid.nx, c.grid.ny, rx, world.size() / rx);
      out.push_back({rx, world.size() / rx});
    } catch (const std::invalid_argument&) {}
  }
  for (const Layout& l : out)
    if (world.size() == 4 && l.rx == 2) return {l};
  return out;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

double relative(double a, double b) { return a == b ? 0.0 : std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300); }

// What the serial run ends with: its state, then the scalars compared.
enum Scalar {
  kSteps,
  kTime,
  kFallback,
  kTFloor,
  kNuFloor,
  kRetries,
  kMass,
  kEnergy,
  kMassAdded,
  kZcm,
  kPlate,
  kUxMass,
  kMa,
  kDpdz,
  kDpdx,
  kMach5,
  kPositivitySteps,
  kScalars
};

// advance_to, counting the steps whose dt the positivity limit set (the limit a decomposed run
// must rebuild from the ranks' per-direction maxima, not take as a minimum of theirs).
double advance_counting(Simulation& sim, double t_end) {
  double positivity = 0;
  while (sim.time() < t_end) {
    sim.step_towards(t_end);
    positivity += sim.last_step().bound == StepBound::positivity ? 1.0 : 0.0;
  }
  return positivity;
}

std::vector<double> scalars_of(Simulation& sim, double positivity_steps) {
  const Counters& k = sim.counters();
  const Totals t = sim.totals();
  const StepDiagnostics& d = sim.diagnostics();
  const double ma5 = sim.mass_fraction_max(CellQuantity::mach, 0.05);
  return {double(sim.steps()), sim.time(),     k.fallback_cells, k.T_floor_cells,
          k.nu_floor_cells,    k.step_retries, t.mass,           t.energy,
          k.mass_added,        d.z_cm,         d.plate_force,    d.ux_mass,
          d.ma_1pct,           d.dpdz_1pct,    d.dpdx_1pct,      ma5,
          positivity_steps};
}

// The serial run to t_end, on rank 0 alone (on one rank of an oversubscribed machine the others
// would only slow it), shared with every rank: the state, then the scalars.
std::vector<double> serial_reference(const SimConfig& c, double t_end, const Communicator& world) {
  std::vector<double> mine;
  if (world.root()) {
    Simulation serial(c);
    serial.set_per_step_diagnostics(true);
    const double pos = advance_counting(serial, t_end);
    mine = serial.conserved();
    const std::vector<double> sc = scalars_of(serial, pos);
    mine.insert(mine.end(), sc.begin(), sc.end());
    std::printf(
        "serial: %ld steps (%.0f bound by positivity), fallback %.0f cells, %.0f retries, floors %.0f nu / %.0f T\n",
        serial.steps(), pos, sc[kFallback], sc[kRetries], sc[kNuFloor], sc[kTFloor]);
  }
  return world.all_gather(mine);  // rank 0's values on every rank
}

// Run each layout for the same span as the serial run; compare.
double cycles(const SimConfig& c, double n) { return n * Plate::from(c.drive).period(); }

void expect_decomposition_independent(const SimConfig& c, double t_end, bool expect_fallback,
                                      bool expect_positivity_bound = false) {
  const Communicator world = Communicator::world();
  std::vector<double> ref = serial_reference(c, t_end, world);
  const std::vector<double> k(ref.end() - kScalars, ref.end());
  ref.resize(ref.size() - kScalars);
  if (expect_positivity_bound) {
    EXPECT_GT(k[kPositivitySteps], 0) << "no step was bound by the positivity limit: the case tests nothing";
  }
  if (expect_fallback) {
    EXPECT_GT(k[kFallback], 0) << "the case no longer reaches the fallback";
  }
  const std::vector<Layout> ls = layouts(world, c);
  ASSERT_FALSE(ls.empty());
  for (const Layout& l : ls) {
    const Decomposition d = Decomposition::choose(world.size(), world.rank(), c.grid.nx, c.grid.ny, l.rx, l.ry);
    Simulation sim(c, d, world);
    sim.set_per_step_diagnostics(true);
    const double pos = advance_counting(sim, t_end);
    const std::string what = d.describe();
    EXPECT_TRUE(bitwise_equal(sim.conserved(), ref)) << what << ": the state differs from the serial run's";
    const std::vector<double> m = scalars_of(sim, pos);
    // The clock and the counts of cells (sums of integers) are exact; so are the 1%-mass maxima
    // (cell values; the global histograms' mass sums could move one only at a tie within
    // round-off). Sums of doubles differ in the last bits (printed).
    for (int q : {kSteps, kTime, kFallback, kTFloor, kNuFloor, kRetries, kMa, kDpdz, kDpdx, kMach5, kPositivitySteps})
      EXPECT_EQ(m[q], k[q]) << what << ": scalar " << q;
    double sums = 0;
    for (int q : {kMass, kEnergy, kMassAdded, kZcm, kPlate, kUxMass}) sums = std::fmax(sums, relative(m[q], k[q]));
    EXPECT_LT(sums, 1e-12) << what;
    if (world.root())
      std::printf(
          "%s: state bitwise equal; sums (mass, energy, floor mass, z_cm, plate force, <|u_x|>) differ by "
          "%.1e at most; Ma_1%% %.17g\n",
          what.c_str(), sums, m[kMa]);
  }
}

TEST(Decomposed, ShakenLayer3dAtTheFirstImpactIsBitwiseTheSerialRun) {
  const SimConfig c = shaken(12, 8, 40, 3.0);
  expect_decomposition_independent(c, cycles(c, 1.1), true);
}

TEST(Decomposed, ShakenLayerQuasi2dIsBitwiseTheSerialRun) {
  const SimConfig c = shaken(24, 1, 40, 3.0);
  expect_decomposition_independent(c, cycles(c, 1.1), true);
}

TEST(Decomposed, ExplicitTransportWithoutSuperTimeSteppingIsBitwiseTheSerialRun) {
  SimConfig c = shaken(12, 8, 40, 2.2);
  c.numerics.parabolic = Parabolic::explicit_stages;
  expect_decomposition_independent(c, cycles(c, 0.3), false);
}

// At cfl = 0.9 in 2D the fallback's positivity limit (1 / sum_d max (|u_d| + c)/dx_d) sets dt
// wherever it is below the acoustic one: the x and z maxima lie in different cells, here often on
// different ranks.
TEST(Decomposed, Quasi2dStepsBoundByThePositivityLimitAreTheSerialRunsSteps) {
  SimConfig c = shaken(24, 1, 40, 3.0);
  c.numerics.cfl = 0.9;
  expect_decomposition_independent(c, cycles(c, 0.6), false, true);
}

// A fully periodic 3D box (z wraps too: no walls, no gravity): a perturbed uniform gas in motion.
TEST(Decomposed, FullyPeriodicGasIsBitwiseTheSerialRun) {
  SimConfig c = shaken(12, 8, 12, 0.0);
  c.grid.periodic_z = true;
  c.drive.g = 0.0;
  c.problem.name = ProblemKind::uniform;
  c.problem.state = FlowState{0.3, 0.2, -0.1, 0.05, 1.0};
  c.init.perturbation = 0.2;
  expect_decomposition_independent(c, 3.0, false);
}

// Blocks wide enough in x and y (8 x 6 on 2 x 2 ranks, 16 x 3 on 1 x 4) that the fluxes of their
// inner faces run while the halo messages travel (boundary/block_halo.hpp, mesh/halo_split.hpp);
// the narrower blocks above are all rim. Then the same with the overlap turned off.
SimConfig overlapping() {
  SimConfig c = shaken(16, 12, 24, 3.0);
  c.grid.Lz = 40.0;  // the 12 x 8 x 40 layer's height, in 24 cells
  return c;
}

TEST(Decomposed, BlocksThatOverlapTheirHaloWithTheirInnerFacesAreBitwiseTheSerialRun) {
  const SimConfig c = overlapping();
  expect_decomposition_independent(c, cycles(c, 0.3), false);
}

// The tests above take the RKL2 stages fused (the default: numerics/parabolic_stage.cpp), whose
// cells are split around the messages in flight as the faces are. The split pair
// (numerics.rkl2_kernel = "split": every face's viscous flux into F, its early faces while the
// messages travel, then the stage): bitwise the serial run too, with room for the overlap and
// through the first impact.
TEST(Decomposed, SplitStagesOverlappingTheHaloAreBitwiseTheSerialRun) {
  SimConfig c = overlapping();
  c.numerics.rkl2_kernel = Rkl2Kernel::split;
  expect_decomposition_independent(c, cycles(c, 0.3), false);
}

TEST(Decomposed, SplitStagesInAShakenLayerAtTheFirstImpactAreBitwiseTheSerialRun) {
  SimConfig c = shaken(24, 1, 40, 3.0);
  c.numerics.rkl2_kernel = Rkl2Kernel::split;
  expect_decomposition_independent(c, cycles(c, 1.1), true);
}

TEST(Decomposed, TheHaloWithoutOverlapIsBitwiseTheSerialRunToo) {
  ::setenv("GRANHYDRO_HALO_OVERLAP", "0", 1);
  const SimConfig c = overlapping();
  expect_decomposition_independent(c, cycles(c, 0.3), false);
  ::unsetenv("GRANHYDRO_HALO_OVERLAP");
}

// The serial run to t1 and then to t2 (the checkpoint's time is landed on, as by the runs that
// restart from it), on rank 0, shared with every rank.
std::vector<double> serial_through(const SimConfig& c, double t1, double t2, const Communicator& world) {
  std::vector<double> ref;
  Simulation serial(c);
  if (world.root()) {
    serial.advance_to(t1);
    serial.advance_to(t2);
    ref = serial.conserved();
  }
  return world.all_gather(ref);
}

FileBlock file_block_of(const Simulation& sim, const Communicator& comm) {
  return file_block(sim.fields().grid, sim.whole_grid(), comm.fortran_handle());
}

CheckpointState checkpoint_of(const Simulation& sim, bool by_blocks) {
  CheckpointState s;
  s.grid = grid_shape(sim.whole_grid());
  s.conserved = by_blocks ? sim.conserved_block() : sim.conserved();
  s.time = sim.time();
  s.step = sim.steps();
  s.dt = sim.last_dt();
  s.config = "test";
  return s;
}

// The first ceil(N/2) ranks (the others stand by), as a communicator of their own.
int half(const Communicator& world) { return (world.size() + 1) / 2; }

// A checkpoint written from the decomposed run (gathered; rank 0 writes the file) restarts on
// half the ranks (rounded up; the others stand by) and on one, and continues bit for bit.
TEST(Decomposed, ACheckpointWrittenOnNRanksRestartsOnFewerBitForBit) {
  const Communicator world = Communicator::world();
  const SimConfig c = shaken(12, 8, 40, 3.0);
  const double period = Plate::from(c.drive).period(), t1 = 0.6 * period, t2 = 1.1 * period;
  const std::vector<double> ref = serial_through(c, t1, t2, world);

  const std::string dir = (std::filesystem::temp_directory_path() / "granhydro_mpi_restart").string();
  const std::string path = dir + "/checkpoint.h5";
  {
    Simulation sim(c, Decomposition::choose(world.size(), world.rank(), c.grid.nx, c.grid.ny), world);
    sim.advance_to(t1);
    const CheckpointState s = checkpoint_of(sim, false);
    if (world.root()) {
      std::filesystem::create_directories(dir);
      write_checkpoint(path, s);
    }
    world.barrier();
  }
  const CheckpointState s = read_checkpoint(path);
  const int m = half(world);
  const Communicator part = world.split(world.rank() < m ? 0 : 1);
  if (world.rank() < m) {
    Simulation sim(c, Decomposition::choose(m, part.rank(), c.grid.nx, c.grid.ny), part);
    sim.restore(s.conserved, s.time, s.step, s.dt, Counters());
    sim.advance_to(t2);
    EXPECT_TRUE(bitwise_equal(sim.conserved(), ref)) << world.size() << " ranks -> " << m;
  }
  if (world.root()) {
    Simulation one(c);
    one.restore(s.conserved, s.time, s.step, s.dt, Counters());
    one.advance_to(t2);
    EXPECT_TRUE(bitwise_equal(one.conserved(), ref)) << world.size() << " ranks -> 1";
  }
  world.barrier();
  if (world.root()) std::filesystem::remove_all(dir);
}

// The same through parallel HDF5 both ways: written by every rank (each its block), read back by
// blocks on half the ranks (no rank holding the whole state), and the run continues bit for bit.
TEST(Decomposed, ACheckpointWrittenByBlocksRestartsByBlocksOnFewerRanksBitForBit) {
  if (!block_writes_available()) GTEST_SKIP() << "this build's HDF5 is serial: output is gathered onto rank 0";
  const Communicator world = Communicator::world();
  const SimConfig c = shaken(12, 8, 40, 3.0);
  const double period = Plate::from(c.drive).period(), t1 = 0.6 * period, t2 = 1.1 * period;
  const std::vector<double> ref = serial_through(c, t1, t2, world);

  const std::string dir = (std::filesystem::temp_directory_path() / "granhydro_mpi_restart_blocks").string();
  const std::string path = dir + "/checkpoint.h5";
  if (world.root()) std::filesystem::create_directories(dir);
  world.barrier();
  {
    Simulation sim(c, Decomposition::choose(world.size(), world.rank(), c.grid.nx, c.grid.ny), world);
    sim.advance_to(t1);
    write_checkpoint_block(path, file_block_of(sim, world), checkpoint_of(sim, true));
  }
  const int m = half(world);
  const Communicator part = world.split(world.rank() < m ? 0 : 1);
  if (world.rank() < m) {
    try {  // the reads throw on every rank of `part` or on none; none may skip the barrier below
      Simulation sim(c, Decomposition::choose(m, part.rank(), c.grid.nx, c.grid.ny), part);
      CheckpointState s = read_checkpoint_meta(path, part.fortran_handle());
      EXPECT_TRUE(s.conserved.empty());
      read_checkpoint_block(path, file_block_of(sim, part), s);
      EXPECT_EQ(s.conserved.size(), size_t(kNCons) * sim.fields().grid.cells());
      sim.restore(s.conserved, s.time, s.step, s.dt, Counters());
      sim.advance_to(t2);
      EXPECT_TRUE(bitwise_equal(sim.conserved(), ref)) << world.size() << " ranks -> " << m << ", by blocks";
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << " (" << world.size() << " ranks -> " << m << ")";
    }
  }
  world.barrier();
  if (world.root()) std::filesystem::remove_all(dir);
}

// Written by every rank together (parallel HDF5, each rank its block), a checkpoint and a snapshot
// read back as the ones rank 0 writes from the gathered fields: every value, bit for bit, and the
// checkpoint's state checksum (which read_checkpoint verifies) independent of the layout.
TEST(Decomposed, CheckpointAndSnapshotWrittenByBlocksReadBackAsTheGatheredOnes) {
  if (!block_writes_available()) GTEST_SKIP() << "this build's HDF5 is serial: output is gathered onto rank 0";
  const Communicator world = Communicator::world();
  const SimConfig c = shaken(12, 8, 40, 3.0);
  Simulation sim(c, Decomposition::choose(world.size(), world.rank(), c.grid.nx, c.grid.ny), world);
  sim.advance_to(0.3 * Plate::from(c.drive).period());
  const FileBlock block = file_block_of(sim, world);

  const std::string dir = (std::filesystem::temp_directory_path() / "granhydro_mpi_blocks").string();
  if (world.root()) std::filesystem::create_directories(dir);
  world.barrier();
  CheckpointState s;
  s.grid = block.whole;
  s.time = sim.time();
  s.step = sim.steps();
  s.dt = sim.last_dt();
  s.scalars = {{"mass_added", 1.5e-7}, {"snapshot_index", 3.0}};
  s.config = "[grid]\nnx = 12\n";
  s.version = "test";
  s.conserved = sim.conserved_block();
  write_checkpoint_block(dir + "/blocks.h5", block, s);
  s.conserved = sim.conserved(true);
  if (world.root()) write_checkpoint(dir + "/gathered.h5", s);

  SnapshotMeta meta;
  meta.time = sim.time();
  meta.step = sim.steps();
  meta.config = s.config;
  std::vector<HostField> fields = snapshot_fields(sim.fields(), c.granular);
  write_snapshot_block(dir + "/snap_blocks.h5", block, meta, fields);
  for (HostField& f : fields) f.data = sim.whole_interior(f.data, 1, true);
  if (world.root()) write_snapshot(dir + "/snap_gathered.h5", block.whole, meta, fields);
  world.barrier();

  // Rank 0 reads; an exception must not keep it from the barrier the others wait at.
  if (world.root()) {
    try {
      const CheckpointState a = read_checkpoint(dir + "/blocks.h5"), b = read_checkpoint(dir + "/gathered.h5");
      EXPECT_TRUE(bitwise_equal(a.conserved, b.conserved)) << world.size() << " ranks";
      EXPECT_EQ(a.step, b.step);
      EXPECT_EQ(a.scalars, b.scalars);
      EXPECT_EQ(a.config, b.config);
      for (const HostField& f : fields) {
        EXPECT_TRUE(bitwise_equal(read_snapshot_field(dir + "/snap_blocks.h5", f.name),
                                  read_snapshot_field(dir + "/snap_gathered.h5", f.name)))
            << f.name << ", " << world.size() << " ranks";
      }
      EXPECT_FALSE(std::filesystem::exists(dir + "/blocks.h5.tmp"));
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << " (" << world.size() << " ranks)";
    }
  }
  world.barrier();
  if (world.root()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace granhydro
