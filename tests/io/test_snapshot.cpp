// HDF5 snapshots and the XDMF sidecar: exact round trip, layout, and every failure as IoError.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "granhydro/io/hdf5_util.hpp"
#include "granhydro/io/snapshot.hpp"
#include "granhydro/io/xdmf_series.hpp"
#include "io_test_util.hpp"

using granhydro::GridShape;
using granhydro::HostField;
using granhydro::IoError;
using granhydro::SeriesEntry;
using granhydro::SnapshotMeta;
using granhydro::testing::TempDir;
namespace h5 = granhydro::h5;

namespace {

// nx, ny, nz all different, so a transposed layout cannot pass.
GridShape grid753() {
  GridShape g;
  g.nx = 7;
  g.ny = 3;
  g.nz = 5;
  g.dx = 0.5;
  g.dy = 0.25;
  g.dz = 0.125;
  return g;
}

std::size_t cells(const GridShape& g) { return static_cast<std::size_t>(g.nx) * g.ny * g.nz; }

// A field whose value encodes its (i, j, k) plus an offset, and a few awkward doubles.
HostField index_field(const GridShape& g, const std::string& name, double offset) {
  HostField f{name, std::vector<double>(cells(g))};
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) f.data[(k * g.ny + j) * g.nx + i] = offset + i + 100.0 * j + 10000.0 * k;
  f.data[1] = -0.0;
  f.data[2] = std::numeric_limits<double>::denorm_min();
  f.data[3] = 1.0 / 3.0;
  return f;
}

std::vector<HostField> sample_fields(const GridShape& g) {
  return {index_field(g, "nu", 0.0), index_field(g, "ux", 0.5), index_field(g, "T", 1e-3)};
}

SnapshotMeta sample_meta() {
  SnapshotMeta m;
  m.time = 12.375;
  m.cycle = 3.25;
  m.phase = 0.25;
  m.step = 123456789012L;
  m.plate_z = 0.0123;
  m.plate_v = -0.5;
  m.g_eff = 1.75;
  m.config = "[grid]\nnx = 7\n# unicode: \xce\xbd = 0.3\n";
  m.version = "granhydro test";
  return m;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

template <class F>
std::string io_error_message(F&& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Snapshot, WriteAndReadBackEveryFieldExactly) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  const GridShape g = grid753();
  const auto fields = sample_fields(g);
  granhydro::write_snapshot(path, g, sample_meta(), fields);
  for (const HostField& f : fields) {
    EXPECT_TRUE(same_bits(granhydro::read_snapshot_field(path, f.name), f.data)) << f.name;
  }
}

TEST(Snapshot, DatasetsAreNzNyNxAndAttributesAreStored) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  const GridShape g = grid753();
  const SnapshotMeta m = sample_meta();
  granhydro::write_snapshot(path, g, m, sample_fields(g));

  const std::string ctx = "test";
  h5::Handle f = h5::open_file_readonly(path, ctx);
  h5::Handle fields = h5::open_group(f.get(), "fields", ctx);
  EXPECT_EQ(h5::dataset_dims(fields.get(), "nu", ctx), (std::vector<hsize_t>{5, 3, 7}));
  const hid_t r = f.get();
  EXPECT_EQ(h5::read_attr_double(r, "time", ctx), m.time);
  EXPECT_EQ(h5::read_attr_double(r, "cycle", ctx), m.cycle);
  EXPECT_EQ(h5::read_attr_double(r, "phase", ctx), m.phase);
  EXPECT_EQ(h5::read_attr_int64(r, "step", ctx), m.step);
  EXPECT_EQ(h5::read_attr_double(r, "plate_z", ctx), m.plate_z);
  EXPECT_EQ(h5::read_attr_double(r, "plate_v", ctx), m.plate_v);
  EXPECT_EQ(h5::read_attr_double(r, "g_eff", ctx), m.g_eff);
  EXPECT_EQ(h5::read_attr_double(r, "dx", ctx), g.dx);
  EXPECT_EQ(h5::read_attr_double(r, "dy", ctx), g.dy);
  EXPECT_EQ(h5::read_attr_double(r, "dz", ctx), g.dz);
  EXPECT_EQ(h5::read_attr_int64(r, "nx", ctx), g.nx);
  EXPECT_EQ(h5::read_attr_int64(r, "ny", ctx), g.ny);
  EXPECT_EQ(h5::read_attr_int64(r, "nz", ctx), g.nz);
  EXPECT_EQ(h5::read_attr_string(r, "config", ctx), m.config);
  EXPECT_EQ(h5::read_attr_string(r, "version", ctx), m.version);
  EXPECT_EQ(h5::read_attr_string(r, "format", ctx), "granhydro-snapshot");
}

TEST(Snapshot, FieldSizeMismatchThrowsAndWritesNothing) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  const GridShape g = grid753();
  auto fields = sample_fields(g);
  fields[1].data.pop_back();
  const std::string msg = io_error_message([&] { granhydro::write_snapshot(path, g, sample_meta(), fields); });
  EXPECT_NE(msg.find("'ux'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(granhydro::testing::exists(path));
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(Snapshot, InvalidOrDuplicateFieldNamesThrow) {
  TempDir dir;
  const GridShape g = grid753();
  auto bad = sample_fields(g);
  bad[0].name = "a/b";
  EXPECT_THROW(granhydro::write_snapshot(dir.file("a.h5"), g, sample_meta(), bad), IoError);
  auto dup = sample_fields(g);
  dup[1].name = dup[0].name;
  EXPECT_THROW(granhydro::write_snapshot(dir.file("b.h5"), g, sample_meta(), dup), IoError);
}

TEST(Snapshot, NonexistentDirectoryThrowsNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/snap.h5");
  const GridShape g = grid753();
  const std::string msg =
      io_error_message([&] { granhydro::write_snapshot(path, g, sample_meta(), sample_fields(g)); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
}

TEST(Snapshot, TempFileDoesNotRemainAndOverwriteReplaces) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  const GridShape g = grid753();
  granhydro::write_snapshot(path, g, sample_meta(), sample_fields(g));
  EXPECT_TRUE(granhydro::testing::exists(path));
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));

  std::vector<HostField> second = {index_field(g, "nu", 7.0)};
  granhydro::write_snapshot(path, g, sample_meta(), second);
  EXPECT_TRUE(same_bits(granhydro::read_snapshot_field(path, "nu"), second[0].data));
  EXPECT_THROW(granhydro::read_snapshot_field(path, "ux"), IoError);  // the old file is gone
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(Snapshot, DiskFullIsAnIoErrorAndLeavesNoFile) {
  TempDir dir;
  const std::string path = dir.file("big.h5");
  GridShape g;
  g.nx = 64;
  g.ny = 16;
  g.nz = 64;  // 512 KiB per field
  std::vector<HostField> fields = {{"nu", std::vector<double>(cells(g), 0.5)},
                                   {"T", std::vector<double>(cells(g), 1.5)}};
  std::string msg;
  {
    granhydro::testing::FileSizeLimit limit(256 * 1024);
    msg = io_error_message([&] { granhydro::write_snapshot(path, g, sample_meta(), fields); });
  }
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(granhydro::testing::exists(path));
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(Snapshot, ReadingMissingFileOrFieldThrows) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  EXPECT_THROW(granhydro::read_snapshot_field(path, "nu"), IoError);
  const GridShape g = grid753();
  granhydro::write_snapshot(path, g, sample_meta(), sample_fields(g));
  EXPECT_THROW(granhydro::read_snapshot_field(path, "rho"), IoError);
  EXPECT_THROW(granhydro::read_snapshot_field(path, "../nu"), IoError);
  granhydro::testing::write_bytes(dir.file("garbage.h5"), std::vector<char>(1000, 'x'));
  EXPECT_THROW(granhydro::read_snapshot_field(dir.file("garbage.h5"), "nu"), IoError);
}

TEST(Xdmf, SeriesNamesEveryFieldWithCellShapeAndNodeTopology) {
  TempDir dir;
  const std::string xmf = dir.file("series.xmf");
  const GridShape g = grid753();
  granhydro::write_xdmf_series(xmf, g, {SeriesEntry{"a.h5", 0.0, {"nu", "T"}}, SeriesEntry{"b.h5", 0.1, {"nu"}}});
  EXPECT_FALSE(granhydro::testing::exists(xmf + ".tmp"));
  const std::vector<char> bytes = granhydro::testing::read_bytes(xmf);
  const std::string text(bytes.begin(), bytes.end());
  auto count = [&text](const std::string& s) {
    std::size_t n = 0;
    for (auto p = text.find(s); p != std::string::npos; p = text.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<Xdmf Version=\"3.0\""), 1u);
  EXPECT_EQ(count("CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count("TopologyType=\"3DCoRectMesh\" Dimensions=\"6 4 8\""), 2u);
  EXPECT_EQ(count("Dimensions=\"5 3 7\">a.h5:/fields/nu<"), 1u);
  EXPECT_EQ(count("Dimensions=\"5 3 7\">a.h5:/fields/T<"), 1u);
  EXPECT_EQ(count("Dimensions=\"5 3 7\">b.h5:/fields/nu<"), 1u);
  EXPECT_EQ(count(">0.125 0.25 0.5<"), 2u);  // spacing dz dy dx
  EXPECT_EQ(count("<Time Value=\"0.10000000000000001\"/>"), 1u);
}

TEST(Xdmf, NonexistentDirectoryThrows) {
  TempDir dir;
  EXPECT_THROW(granhydro::write_xdmf_series(dir.file("nope/series.xmf"), grid753(), {}), IoError);
}
