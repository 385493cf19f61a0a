// The memory estimate before a run (driver/memory.hpp): it counts exactly the bytes Fields
// allocates, and check_memory refuses a grid above the available memory with both numbers.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>

#include "granhydro/config/config_file.hpp"
#include "granhydro/driver/memory.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/numerics/super_time_step.hpp"

using namespace granhydro;

namespace {

// Restores GRANHYDRO_MEMORY_AVAILABLE when it goes out of scope.
struct AvailableOverride {
  explicit AvailableOverride(const char* bytes) {
    const char* old = std::getenv("GRANHYDRO_MEMORY_AVAILABLE");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("GRANHYDRO_MEMORY_AVAILABLE", bytes, 1);
  }
  ~AvailableOverride() {
    if (had_)
      setenv("GRANHYDRO_MEMORY_AVAILABLE", old_.c_str(), 1);
    else
      unsetenv("GRANHYDRO_MEMORY_AVAILABLE");
  }
  bool had_ = false;
  std::string old_;
};

SimConfig grid_config(int nx, int ny, int nz) {
  SimConfig c;
  c.grid.nx = nx;
  c.grid.ny = ny;
  c.grid.nz = nz;
  c.grid.Lx = nx;
  c.grid.Ly = ny;
  c.grid.Lz = nz;
  return c;
}

}  // namespace

TEST(Memory, FieldsBytesIsWhatFieldsAllocates) {
  for (const auto& n : {std::array<int, 3>{1, 1, 64}, std::array<int, 3>{32, 1, 16}, std::array<int, 3>{8, 6, 10}}) {
    const Grid g = Grid::make(n[0], n[1], n[2], n[0], n[1], n[2]);
    for (const bool sts : {false, true}) {
      const Fields f(g, sts, sts);  // with the fused stage's W_next
      double bytes =
          double(f.U.span() + f.U0.span() + f.W.span() + f.flag.span() + f.eos_cache.span()) * sizeof(double);
      for (const auto& F : f.F) bytes += double(F.span()) * sizeof(double);
      bytes += double(f.U_step.span() + f.Y_prev.span() + f.M0.span() + f.W_next.span()) * sizeof(double);
      EXPECT_EQ(Fields::bytes(g, sts, sts), bytes) << n[0] << " x " << n[1] << " x " << n[2] << " sts " << sts;
      EXPECT_EQ(Fields::bytes(g, sts), bytes - double(f.W_next.span()) * sizeof(double)) << "without W_next";
      SimConfig c = grid_config(n[0], n[1], n[2]);
      c.numerics.parabolic = sts ? Parabolic::rkl2 : Parabolic::explicit_stages;
      EXPECT_LE(Fields::bytes(g, sts, uses_fused_stage(c.numerics)), estimate_memory(c).total);
      c.numerics.rkl2_kernel = Rkl2Kernel::fused;  // the estimate counts W_next when it is allocated
      EXPECT_EQ(uses_fused_stage(c.numerics), sts);
      EXPECT_LE(Fields::bytes(g, sts, sts), estimate_memory(c).total);
    }
  }
}

TEST(Memory, HugeGridIsRefusedWithTheEstimateAndWhatIsAvailable) {
  const AvailableOverride avail("1e12");
  std::string msg;
  try {
    check_memory(grid_config(100000, 100000, 100000));
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  EXPECT_NE(
      msg.find("grid 100000 x 100000 x 100000 (1e+15 cells) needs about 583 PiB of memory (solver arrays 476 PiB"),
      std::string::npos)
      << msg;
  EXPECT_NE(msg.find("only 931 GiB is available (GRANHYDRO_MEMORY_AVAILABLE)"), std::string::npos) << msg;
  EXPECT_NO_THROW(check_memory(grid_config(64, 1, 64)));
}

TEST(Memory, AGridJustAboveTheAvailableMemoryIsRefused) {
  const SimConfig c = grid_config(100, 1, 100);
  const double need = estimate_memory(c).total;
  {
    const AvailableOverride avail(std::to_string(need * 1.01).c_str());
    EXPECT_NO_THROW(check_memory(c));
  }
  const AvailableOverride avail(std::to_string(need * 0.99).c_str());
  EXPECT_THROW(check_memory(c), ConfigError);
}

TEST(Memory, AvailableMemoryIsMeasured) {
  const AvailableMemory a = available_memory();
  EXPECT_GT(a.bytes, 0.0) << a.source;  // Linux: MemAvailable
  EXPECT_FALSE(a.source.empty());
}

TEST(Memory, ADecomposedRunNeedsItsBlockTimesTheRanksOfItsNode) {
  // 400 x 400 x 64 on 4 x 4 ranks: blocks of 100 x 100. Written by blocks (parallel HDF5) a rank
  // holds a sixteenth of the grid and a bit (ghosts); gathered, rank 0 also holds whole outputs.
  const SimConfig c = grid_config(400, 400, 64);
  const double whole = estimate_memory(c, true).total;
  RankShare blocks;
  blocks.nx = blocks.ny = 100;
  blocks.whole_outputs = false;
  const double one = estimate_memory(c, true, blocks).total;
  EXPECT_LT(one, whole / 12);
  EXPECT_GT(one, whole / 16);
  RankShare gathered = blocks;
  gathered.whole_outputs = true;
  EXPECT_GT(estimate_memory(c, true, gathered).host, estimate_memory(c, true).host * 0.9);
  {
    // room for one rank's block but not the whole grid: one rank on each node fits
    const AvailableOverride avail(std::to_string(one * 1.5).c_str());
    EXPECT_THROW(check_memory(c, true), ConfigError);
    EXPECT_NO_THROW(check_memory(c, true, blocks));
    blocks.ranks_on_node = 2;  // two ranks on this node do not
    std::string msg;
    try {
      check_memory(c, true, blocks);
    } catch (const ConfigError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("for each of the 2 ranks on this node"), std::string::npos) << msg;
    EXPECT_NE(msg.find("or fewer ranks on a node"), std::string::npos) << msg;
  }
}
