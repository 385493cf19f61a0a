// write_sample_snapshot OUTDIR: snapshots with analytic fields for the Python checks of the HDF5 /
// XDMF layout (tests/io/test_snapshot_xdmf.py) and of tools/side_view.py. The formulas and
// constants here are repeated in tests/io/sample_fields.py; change both together.
//   OUTDIR/snap_000000.h5, snap_000001.h5, series.xmf   7 x 3 x 5 cells (nx, ny, nz all differ)
//   OUTDIR/slab.h5                                       16 x 1 x 12 (quasi-2D, ny = 1)
//   OUTDIR/column.h5                                     1 x 1 x 40 (a 1D column, nx = ny = 1)
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "granhydro/io/snapshot.hpp"
#include "granhydro/io/xdmf_series.hpp"

namespace {

using granhydro::GridShape;
using granhydro::HostField;
using granhydro::SnapshotMeta;

constexpr double kPi = 3.14159265358979323846;
constexpr double kAmplitude = 0.1;  // plate amplitude A
constexpr double kFrequency = 2.0;  // plate frequency f

SnapshotMeta plate_meta(double t, long step) {
  SnapshotMeta m;
  const double w = 2 * kPi * kFrequency;
  m.time = t;
  m.cycle = kFrequency * t;
  m.phase = m.cycle - std::floor(m.cycle);
  m.step = step;
  m.plate_z = kAmplitude * (1 - std::cos(w * t));
  m.plate_v = kAmplitude * w * std::sin(w * t);
  m.g_eff = 1 + kAmplitude * w * w * std::cos(w * t);
  m.config = "# sample\n[plate]\namplitude = 0.1\nfrequency = 2.0\nstep = " + std::to_string(step) + "\n";
  m.version = "granhydro sample writer";
  return m;
}

// nu = 0.3 + (0.2 sin(2 pi x / Lx) + 0.05) cos(pi z / Lz) + 0.1 t;  T = 1 + x + 10 y + 100 z + t;
// index = i + 100 j + 10000 k, at cell centres x = (i + 1/2) dx etc.
std::vector<HostField> analytic_fields(const GridShape& g, double t) {
  const double lx = g.nx * g.dx, lz = g.nz * g.dz;
  std::vector<HostField> f = {{"nu", {}}, {"T", {}}, {"index", {}}};
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = (i + 0.5) * g.dx, y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
        f[0].data.push_back(0.3 + (0.2 * std::sin(2 * kPi * x / lx) + 0.05) * std::cos(kPi * z / lz) + 0.1 * t);
        f[1].data.push_back(1 + x + 10 * y + 100 * z + t);
        f[2].data.push_back(i + 100.0 * j + 10000.0 * k);
      }
  return f;
}

GridShape grid(int nx, int ny, int nz, double dx, double dy, double dz) {
  GridShape g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.dx = dx;
  g.dy = dy;
  g.dz = dz;
  return g;
}

void write_series(const std::string& dir) {
  const GridShape g = grid(7, 3, 5, 0.5, 0.75, 0.25);
  const double times[] = {0.0, 0.3125};
  std::vector<granhydro::SeriesEntry> entries;
  for (int n = 0; n < 2; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "snap_%06d.h5", n);
    const auto fields = analytic_fields(g, times[n]);
    granhydro::write_snapshot(dir + "/" + name, g, plate_meta(times[n], 100L * n), fields);
    entries.push_back({name, times[n], {"nu", "T", "index"}});
  }
  granhydro::write_xdmf_series(dir + "/series.xmf", g, entries);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  try {
    write_series(dir);
    const GridShape slab = grid(16, 1, 12, 1.0, 1.0, 1.0);
    granhydro::write_snapshot(dir + "/slab.h5", slab, plate_meta(0.125, 7), analytic_fields(slab, 0.125));
    const GridShape column = grid(1, 1, 40, 1.0, 1.0, 0.5);
    granhydro::write_snapshot(dir + "/column.h5", column, plate_meta(0.2, 9), analytic_fields(column, 0.2));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_sample_snapshot: %s\n", e.what());
    return 1;
  }
  return 0;
}
