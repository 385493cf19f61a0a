// Checkpoint/restart through the real driver: running 2N steps equals running N, checkpointing,
// restarting and running N more, bit for bit (fields, time, dt, step and the whole history file).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "granhydro/app/run_program.hpp"
#include "granhydro/io/checkpoint.hpp"

namespace fs = std::filesystem;
using namespace granhydro;

namespace {

std::string temp_dir() {
  char tmpl[] = "/tmp/granhydro_restart_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A small shaken quasi-2D layer whose snapshot landings shorten steps (they must replay exactly).
void write_config(const std::string& path, const std::string& out_dir) {
  std::ofstream f(path);
  f << "[grid]\nnx = 24\nnz = 48\nLx = 24\nLz = 24\n"
       "[init]\nperturbation = 0.02\nseed = 11\n"
       "[run]\ncycles = 50\n"
       "[output]\ndir = \""
    << out_dir << "\"\nsnapshot_phase = 0.02\nhistory_steps = 10\ncheckpoint_cycles = 0\n";
}

}  // namespace

TEST(Restart, TwoNStepsEqualNPlusRestartPlusN) {
  const std::string root = temp_dir();
  ASSERT_FALSE(root.empty());
  write_config(root + "/a.toml", root + "/a");
  write_config(root + "/b.toml", root + "/b");
  RunOptions a;
  a.config_path = root + "/a.toml";
  a.overrides = {"run.max_steps=400"};
  a.quiet = true;
  ASSERT_EQ(run_program(a), 0);

  RunOptions b1 = a;
  b1.config_path = root + "/b.toml";
  b1.overrides = {"run.max_steps=200"};
  ASSERT_EQ(run_program(b1), 0);
  RunOptions b2;
  b2.restart_path = root + "/b/checkpoint.h5";
  b2.overrides = {"run.max_steps=400"};
  b2.quiet = true;
  ASSERT_EQ(run_program(b2), 0);

  const CheckpointState ca = read_checkpoint(root + "/a/checkpoint.h5");
  const CheckpointState cb = read_checkpoint(root + "/b/checkpoint.h5");
  EXPECT_EQ(ca.step, 400);
  EXPECT_EQ(cb.step, 400);
  EXPECT_EQ(ca.time, cb.time);
  EXPECT_EQ(ca.dt, cb.dt);
  ASSERT_EQ(ca.conserved.size(), cb.conserved.size());
  EXPECT_EQ(std::memcmp(ca.conserved.data(), cb.conserved.data(), ca.conserved.size() * sizeof(double)), 0);
  // the same dt sequence and global sums, line for line
  EXPECT_EQ(read_all(root + "/a/history.csv"), read_all(root + "/b/history.csv"));
  // and the same snapshot series
  EXPECT_EQ(read_all(root + "/a/snapshots.txt"), read_all(root + "/b/snapshots.txt"));
  fs::remove_all(root);
}

TEST(Restart, ExistingOutputFolderIsNeverOverwritten) {
  const std::string root = temp_dir();
  write_config(root + "/a.toml", root + "/a");
  fs::create_directories(root + "/a");
  { std::ofstream(root + "/a/precious.txt") << "data"; }
  RunOptions a;
  a.config_path = root + "/a.toml";
  a.overrides = {"run.max_steps=5"};
  a.quiet = true;
  EXPECT_EQ(run_program(a), 2);
  EXPECT_FALSE(fs::exists(root + "/a/config.toml"));
  a.overwrite = true;  // --overwrite replaces the run's own files only
  EXPECT_EQ(run_program(a), 0);
  EXPECT_EQ(read_all(root + "/a/precious.txt"), "data");
  EXPECT_TRUE(fs::exists(root + "/a/checkpoint.h5"));
  fs::remove_all(root);
}

TEST(Restart, CorruptCheckpointIsRefusedWithExitCode2) {
  const std::string root = temp_dir();
  { std::ofstream(root + "/bad.h5") << "not a checkpoint"; }
  RunOptions r;
  r.restart_path = root + "/bad.h5";
  r.quiet = true;
  EXPECT_EQ(run_program(r), 2);
  r.restart_path = root + "/missing.h5";
  EXPECT_EQ(run_program(r), 2);
  fs::remove_all(root);
}

TEST(Restart, UnwritableOutputFolderFailsCleanly) {
  const std::string root = temp_dir();
  { std::ofstream(root + "/file") << "x"; }
  write_config(root + "/a.toml", root + "/file/sub");  // a folder under a regular file
  RunOptions a;
  a.config_path = root + "/a.toml";
  a.quiet = true;
  EXPECT_EQ(run_program(a), 1);
  fs::remove_all(root);
}
