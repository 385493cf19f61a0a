// Checkpoints: bit-identical round trip, atomic replacement, and every kind of damaged file
// (missing, empty, truncated, garbage, flipped data, missing member, unknown version) as IoError.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "granhydro/io/checkpoint.hpp"
#include "granhydro/io/hdf5_util.hpp"
#include "io_test_util.hpp"

#ifndef GRANHYDRO_IO_TEST_DATA  // set by tests/io/tests.cmake; the compile-only checks lack it
#define GRANHYDRO_IO_TEST_DATA "tests/io/data"
#endif

using granhydro::CheckpointState;
using granhydro::IoError;
using granhydro::testing::TempDir;
namespace h5 = granhydro::h5;

namespace {

CheckpointState sample_state(double seed = 1.0) {
  CheckpointState s;
  s.grid.nx = 6;
  s.grid.ny = 4;
  s.grid.nz = 5;
  s.grid.dx = 0.1;
  s.grid.dy = 1.0 / 3.0;
  s.grid.dz = 0.7;
  s.nvar = 5;
  s.conserved.resize(static_cast<std::size_t>(s.nvar) * 5 * 4 * 6);
  // Full-mantissa values from a fixed LCG, plus the doubles most likely to be mangled.
  std::uint64_t x = 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(seed * 1000);
  for (double& v : s.conserved) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    v = seed * static_cast<double>(x >> 11) / 9007199254740992.0 - 0.25;
  }
  s.conserved[0] = -0.0;
  s.conserved[1] = std::numeric_limits<double>::denorm_min();
  s.conserved[2] = std::numeric_limits<double>::infinity();
  s.conserved[3] = std::numeric_limits<double>::max();
  s.time = 1234.5678901234567 * seed;
  s.step = 9876543210L;
  s.dt = 1.1e-4 / 3.0;
  s.scalars = {{"floor_mass", 1e-300}, {"cap hits", 17.0}, {"sum_\xce\xb5", -0.0}, {"energy_in", 0.1 * seed}};
  s.config = "[run]\nt_end = 100.0\n[grid]\nnx = 6\n\"quoted\" = 'x & <y>'\n";
  s.version = "granhydro 0.1.0 (commit test)";
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const CheckpointState& a, const CheckpointState& b) {
  EXPECT_EQ(a.grid.nx, b.grid.nx);
  EXPECT_EQ(a.grid.ny, b.grid.ny);
  EXPECT_EQ(a.grid.nz, b.grid.nz);
  EXPECT_TRUE(same_bits(a.grid.dx, b.grid.dx));
  EXPECT_TRUE(same_bits(a.grid.dy, b.grid.dy));
  EXPECT_TRUE(same_bits(a.grid.dz, b.grid.dz));
  EXPECT_EQ(a.nvar, b.nvar);
  ASSERT_EQ(a.conserved.size(), b.conserved.size());
  EXPECT_EQ(std::memcmp(a.conserved.data(), b.conserved.data(), a.conserved.size() * sizeof(double)), 0);
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_TRUE(same_bits(a.dt, b.dt));
  EXPECT_EQ(a.step, b.step);
  ASSERT_EQ(a.scalars.size(), b.scalars.size());
  for (const auto& [name, value] : a.scalars) {
    ASSERT_EQ(b.scalars.count(name), 1u) << name;
    EXPECT_TRUE(same_bits(value, b.scalars.at(name))) << name;
  }
  EXPECT_EQ(a.config, b.config);
  EXPECT_EQ(a.version, b.version);
}

std::string read_error(const std::string& path) {
  try {
    (void)granhydro::read_checkpoint(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

// After editing a checkpoint through HDF5, rewrite its text header (docs/output.md) so that the
// file passes the whole-file check and the edit reaches the inner validation. Written from the
// documented format, independently of the library's code.
void reseal(const std::string& path) {
  std::vector<char> bytes = granhydro::testing::read_bytes(path);
  ASSERT_GT(bytes.size(), 512u);
  std::uint64_t h = 14695981039346656037ULL;
  auto mix = [&h](std::uint64_t w) {
    h ^= w;
    h *= 1099511628211ULL;
  };
  for (std::size_t k = 512; k < bytes.size(); k += 8) {
    std::uint64_t w = 0;
    for (std::size_t b = 0; b < 8 && k + b < bytes.size(); ++b) {
      w |= std::uint64_t{static_cast<unsigned char>(bytes[k + b])} << (8 * b);
    }
    mix(w);
  }
  mix(bytes.size() - 512);
  char header[512] = {};
  std::snprintf(header, sizeof header,
                "granhydro checkpoint\nheader_version 1\nfile_bytes %zu\nfnv1a64_words %016llx\n", bytes.size(),
                static_cast<unsigned long long>(h));
  std::memcpy(bytes.data(), header, sizeof header);
  granhydro::testing::write_bytes(path, bytes);
}

// Opens an existing checkpoint for in-place damage by the tests below.
h5::Handle open_rw(const std::string& path) {
  return h5::checked(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "H5Fopen rw");
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitIdentical) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  const CheckpointState s = sample_state();
  granhydro::write_checkpoint(path, s);
  expect_identical(s, granhydro::read_checkpoint(path));
}

TEST(Checkpoint, EmptyScalarsAndEmptyStringsRoundTrip) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  CheckpointState s = sample_state();
  s.scalars.clear();
  s.config.clear();
  s.version.clear();
  granhydro::write_checkpoint(path, s);
  expect_identical(s, granhydro::read_checkpoint(path));
}

TEST(Checkpoint, TempFileDoesNotRemain) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  EXPECT_TRUE(granhydro::testing::exists(path));
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(Checkpoint, OverwritingKeepsAReadableFile) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state(1.0));
  // A stale temporary from a writer killed earlier must not matter.
  granhydro::testing::write_bytes(path + ".tmp", std::vector<char>(333, '\x7f'));
  const CheckpointState second = sample_state(2.0);
  granhydro::write_checkpoint(path, second);
  expect_identical(second, granhydro::read_checkpoint(path));
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(Checkpoint, SizeMismatchOnWriteThrowsAndKeepsOldFile) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  const CheckpointState good = sample_state();
  granhydro::write_checkpoint(path, good);
  CheckpointState bad = sample_state(3.0);
  bad.conserved.pop_back();
  EXPECT_THROW(granhydro::write_checkpoint(path, bad), IoError);
  expect_identical(good, granhydro::read_checkpoint(path));
}

TEST(Checkpoint, DiskFullThrowsAndKeepsTheOldCheckpoint) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  const CheckpointState old = sample_state();
  granhydro::write_checkpoint(path, old);
  CheckpointState big = sample_state(2.0);
  big.grid.nx = big.grid.ny = big.grid.nz = 32;  // 1.25 MiB of conserved data
  big.conserved.assign(static_cast<std::size_t>(big.nvar) * 32 * 32 * 32, 0.25);
  std::string msg;
  {
    granhydro::testing::FileSizeLimit limit(256 * 1024);
    try {
      granhydro::write_checkpoint(path, big);
    } catch (const IoError& e) {
      msg = e.what();
    }
  }
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
  expect_identical(old, granhydro::read_checkpoint(path));
}

TEST(Checkpoint, MissingFileThrows) {
  TempDir dir;
  const std::string msg = read_error(dir.file("nothing.h5"));
  EXPECT_NE(msg.find(dir.file("nothing.h5")), std::string::npos) << msg;
}

TEST(Checkpoint, EmptyFileThrows) {
  TempDir dir;
  granhydro::testing::write_bytes(dir.file("empty.h5"), {});
  EXPECT_NE(read_error(dir.file("empty.h5")).find("corrupt or incomplete"), std::string::npos);
}

TEST(Checkpoint, GarbageFileThrows) {
  TempDir dir;
  std::vector<char> junk(64 * 1024);
  std::uint32_t x = 12345;
  for (char& c : junk) {
    x = x * 1103515245u + 12345u;
    c = static_cast<char>(x >> 24);
  }
  granhydro::testing::write_bytes(dir.file("junk.h5"), junk);
  EXPECT_NE(read_error(dir.file("junk.h5")).find("corrupt or incomplete"), std::string::npos);
  // The HDF5 signature followed by junk is the nastier case: the parser gets further.
  const char sig[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  std::memcpy(junk.data(), sig, sizeof sig);
  granhydro::testing::write_bytes(dir.file("junk2.h5"), junk);
  EXPECT_NE(read_error(dir.file("junk2.h5")).find("corrupt or incomplete"), std::string::npos);
}

TEST(Checkpoint, TruncatedFileThrows) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  const std::vector<char> bytes = granhydro::testing::read_bytes(path);
  ASSERT_GT(bytes.size(), 1000u);
  for (const std::size_t keep :
       {bytes.size() / 2, std::size_t{8}, std::size_t{100}, bytes.size() / 4, 3 * bytes.size() / 4, bytes.size() - 1}) {
    const std::string cut = dir.file("cut" + std::to_string(keep) + ".h5");
    granhydro::testing::write_bytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + keep));
    const std::string msg = read_error(cut);
    EXPECT_NE(msg.find("checkpoint " + cut + " is corrupt or incomplete"), std::string::npos)
        << "kept " << keep << " of " << bytes.size() << " bytes: " << msg;
  }
}

// File offset of value `index` of /conserved (contiguous storage).
std::size_t conserved_offset(const std::string& path, std::size_t index) {
  h5::Handle f = h5::open_file_readonly(path, "test");
  h5::Handle d = h5::checked(H5Dopen2(f.get(), "conserved", H5P_DEFAULT), H5Dclose, path, "H5Dopen");
  const haddr_t offset = H5Dget_offset(d.get());
  EXPECT_NE(offset, HADDR_UNDEF);
  return static_cast<std::size_t>(offset) + 8 * index;
}

// Flips one mantissa bit of conserved value 77 in the file.
void flip_a_data_bit(const std::string& path) {
  std::vector<char> bytes = granhydro::testing::read_bytes(path);
  bytes[conserved_offset(path, 77) + 3] ^= 0x10;
  granhydro::testing::write_bytes(path, bytes);
}

TEST(Checkpoint, FlippedDataBitIsCaughtByTheFileChecksum) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  flip_a_data_bit(path);
  EXPECT_NE(read_error(path).find("file checksum mismatch"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, FlippedDataBitIsCaughtByTheStateChecksum) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  flip_a_data_bit(path);
  reseal(path);  // as if the damage had happened before the file was written
  EXPECT_NE(read_error(path).find("state checksum mismatch"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, RandomDamageNeverCrashesNorReturnsWrongData) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  const CheckpointState s = sample_state();
  granhydro::write_checkpoint(path, s);
  const std::vector<char> good = granhydro::testing::read_bytes(path);
  std::uint32_t x = 2463534242u;  // xorshift32: the same damage on every run
  auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return x;
  };
  const std::string bad = dir.file("bad.h5");
  int rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<char> bytes = good;
    for (std::uint32_t n = 1 + next() % 4; n > 0; --n)
      bytes[next() % bytes.size()] ^= static_cast<char>(1 + next() % 255);
    granhydro::testing::write_bytes(bad, bytes);
    try {
      // Only the header's NUL padding is outside the hash; damage there is harmless.
      expect_identical(s, granhydro::read_checkpoint(bad));
    } catch (const IoError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 250);
}

TEST(Checkpoint, StartsWithAPlainTextHeader) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  const std::vector<char> bytes = granhydro::testing::read_bytes(path);
  const std::string head(bytes.begin(), bytes.begin() + 64);
  EXPECT_EQ(head.rfind("granhydro checkpoint\nheader_version 1\nfile_bytes " + std::to_string(bytes.size()) + "\n", 0),
            0u)
      << head;
}

TEST(Checkpoint, ChangedScalarIsCaughtByTheChecksum) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  {
    h5::Handle f = open_rw(path);
    h5::Handle g = h5::open_group(f.get(), "scalars", path);
    h5::check(H5Adelete(g.get(), "cap hits"), path, "H5Adelete");
    h5::write_attr(g.get(), "cap hits", 18.0, path);
  }
  reseal(path);
  EXPECT_NE(read_error(path).find("state checksum mismatch"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, MissingMemberIsReported) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  {
    h5::Handle f = open_rw(path);
    h5::check(H5Ldelete(f.get(), "scalars", H5P_DEFAULT), path, "H5Ldelete");
  }
  reseal(path);
  EXPECT_NE(read_error(path).find("group scalars is missing"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, UnknownFormatVersionIsReported) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  {
    h5::Handle f = open_rw(path);
    h5::check(H5Adelete(f.get(), "format_version"), path, "H5Adelete");
    h5::write_attr(f.get(), "format_version", std::int64_t{99}, path);
  }
  reseal(path);
  EXPECT_NE(read_error(path).find("unknown format_version 99"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, WrongShapeIsReported) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  {
    h5::Handle f = open_rw(path);
    h5::check(H5Adelete(f.get(), "nvar"), path, "H5Adelete");
    h5::write_attr(f.get(), "nvar", std::int64_t{4}, path);
  }
  reseal(path);
  EXPECT_NE(read_error(path).find("conserved has shape (5, 5, 4, 6)"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, ASnapshotIsNotACheckpoint) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  granhydro::GridShape g;
  granhydro::write_snapshot(path, g, {}, {{"nu", {0.5}}});
  EXPECT_NE(read_error(path).find("no granhydro checkpoint header"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, SwappedValuesAreCaughtByTheStateChecksum) {
  // The format-2 checksum adds up one term per value: each term must depend on where the value
  // sits, or two values trading places would go unnoticed.
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  std::vector<char> bytes = granhydro::testing::read_bytes(path);
  const std::size_t a = conserved_offset(path, 40), b = conserved_offset(path, 41);
  for (int k = 0; k < 8; ++k) std::swap(bytes[a + k], bytes[b + k]);
  granhydro::testing::write_bytes(path, bytes);
  reseal(path);
  EXPECT_NE(read_error(path).find("state checksum mismatch"), std::string::npos) << read_error(path);
}

TEST(Checkpoint, AFormat1CheckpointStillReads) {
  // Written by granhydro 1b1c4db (format 1: the state checksum streams the values in order) from
  // a 4 x 1 x 8 shaken layer after 3 steps.
  const CheckpointState s = granhydro::read_checkpoint(GRANHYDRO_IO_TEST_DATA "/checkpoint_format1.h5");
  EXPECT_EQ(s.step, 3);
  EXPECT_EQ(s.grid.nx, 4);
  EXPECT_EQ(s.grid.nz, 8);
  ASSERT_EQ(s.conserved.size(), 5u * 8 * 4);
  EXPECT_TRUE(same_bits(s.time, 0.17070462675647569));
  EXPECT_TRUE(same_bits(s.conserved[(0 * 8 + 3) * 4 + 2], 0.26620734525468015));
  EXPECT_TRUE(same_bits(s.conserved[(4 * 8 + 0) * 4 + 0], 0.7631427638079283));
}

TEST(Checkpoint, BlockWritesNeedAParallelHdf5) {
  if (granhydro::block_writes_available()) GTEST_SKIP() << "built against a parallel HDF5 (tests/parallel)";
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::FileBlock block;
  const CheckpointState s = sample_state();
  block.whole = s.grid;
  block.nx = s.grid.nx;
  block.ny = s.grid.ny;
  try {
    granhydro::write_checkpoint_block(path, block, s);
    ADD_FAILURE() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel HDF5"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(granhydro::testing::exists(path));
}

// --- the two-step read of a decomposed restart (read_checkpoint_meta, then the block), on one rank
// here (tests/parallel reads blocks on several)

CheckpointState read_in_two_steps(const std::string& path) {
  CheckpointState s = granhydro::read_checkpoint_meta(path, -1);
  EXPECT_TRUE(s.conserved.empty());
  granhydro::FileBlock whole;
  whole.whole = s.grid;
  whole.nx = s.grid.nx;
  whole.ny = s.grid.ny;
  granhydro::read_checkpoint_block(path, whole, s);
  return s;
}

TEST(Checkpoint, ReadInTwoStepsIsTheOneStepRead) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  expect_identical(read_in_two_steps(path), sample_state());
  const std::string old = GRANHYDRO_IO_TEST_DATA "/checkpoint_format1.h5";
  expect_identical(read_in_two_steps(old), granhydro::read_checkpoint(old));
}

TEST(Checkpoint, ReadInTwoStepsCatchesDamageInEitherStep) {
  TempDir dir;
  const std::string path = dir.file("ck.h5");
  granhydro::write_checkpoint(path, sample_state());
  flip_a_data_bit(path);
  try {  // the file's hash, checked before anything is parsed
    (void)granhydro::read_checkpoint_meta(path, -1);
    ADD_FAILURE() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("file checksum mismatch"), std::string::npos) << e.what();
  }
  reseal(path);
  try {  // the state's, once the values are read
    (void)read_in_two_steps(path);
    ADD_FAILURE() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("state checksum mismatch"), std::string::npos) << e.what();
  }
}
