// HDF5 snapshots of the fields (the XDMF sidecar is io/xdmf_series.cpp). Layout (see docs/output.md):
//   /                 attributes time, cycle, phase, step, plate_z, plate_v, g_eff, dx, dy, dz,
//                     nx, ny, nz, config, version, format, format_version
//   /fields/<name>    float64 (nz, ny, nx), C order: i fastest, the solver's host layout
#include "granhydro/io/snapshot.hpp"

#include <cstdint>
#include <cstdio>
#include <set>

#include "granhydro/io/durable_file.hpp"
#include "granhydro/io/hdf5_parallel.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {

namespace {

constexpr const char* kSnapshotFormat = "granhydro-snapshot";
constexpr std::int64_t kSnapshotFormatVersion = 1;

std::string snapshot_context(const std::string& path) { return "snapshot " + path; }

std::size_t cell_count(const GridShape& grid) {
  return static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(grid.nz);
}

// Everything that can be wrong with the arguments is rejected before a file is touched.
void validate_fields(const GridShape& grid, const std::vector<HostField>& fields, const std::string& context) {
  validate_grid(grid, context);
  const std::size_t n = cell_count(grid);
  std::set<std::string> seen;
  for (const HostField& f : fields) {
    if (!valid_field_name(f.name)) throw IoError(context + ": invalid field name '" + f.name + "'");
    if (!seen.insert(f.name).second) throw IoError(context + ": field '" + f.name + "' given twice");
    if (f.data.size() != n) {
      throw IoError(context + ": field '" + f.name + "' has " + std::to_string(f.data.size()) +
                    " values, expected nz*ny*nx = " + std::to_string(grid.nz) + "*" + std::to_string(grid.ny) + "*" +
                    std::to_string(grid.nx) + " = " + std::to_string(n));
    }
  }
}

void write_meta(hid_t root, const GridShape& grid, const SnapshotMeta& meta, const std::string& context) {
  h5::write_attr(root, "format", std::string(kSnapshotFormat), context);
  h5::write_attr(root, "format_version", kSnapshotFormatVersion, context);
  h5::write_attr(root, "time", meta.time, context);
  h5::write_attr(root, "cycle", meta.cycle, context);
  h5::write_attr(root, "phase", meta.phase, context);
  h5::write_attr(root, "step", static_cast<std::int64_t>(meta.step), context);
  h5::write_attr(root, "plate_z", meta.plate_z, context);
  h5::write_attr(root, "plate_v", meta.plate_v, context);
  h5::write_attr(root, "g_eff", meta.g_eff, context);
  h5::write_attr(root, "dx", grid.dx, context);
  h5::write_attr(root, "dy", grid.dy, context);
  h5::write_attr(root, "dz", grid.dz, context);
  h5::write_attr(root, "nx", grid.nx, context);
  h5::write_attr(root, "ny", grid.ny, context);
  h5::write_attr(root, "nz", grid.nz, context);
  h5::write_attr(root, "config", meta.config, context);
  h5::write_attr(root, "version", meta.version, context);
}

void write_fields(hid_t root, const GridShape& grid, const std::vector<HostField>& fields, const std::string& context) {
  h5::Handle group = h5::create_group(root, "fields", context);
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(grid.nz), static_cast<hsize_t>(grid.ny),
                                     static_cast<hsize_t>(grid.nx)};
  for (const HostField& f : fields) h5::write_dataset(group.get(), f.name, dims, f.data.data(), context);
  h5::check(group.close(), context, "H5Gclose of group fields");
}

// The whole file, built in memory (see h5::create_memory_file for why).
h5::FileImage snapshot_image(const std::string& name, const GridShape& grid, const SnapshotMeta& meta,
                             const std::vector<HostField>& fields, const std::string& context) {
  std::size_t bytes = 64 * 1024 + meta.config.size() + meta.version.size();
  for (const HostField& f : fields) bytes += f.data.size() * sizeof(double) + 1024;
  h5::Handle f = h5::create_memory_file(name, bytes, context);
  write_meta(f.get(), grid, meta, context);
  write_fields(f.get(), grid, fields, context);
  return h5::close_to_image(f, context);
}

}  // namespace

void write_snapshot(const std::string& path, const GridShape& grid, const SnapshotMeta& meta,
                    const std::vector<HostField>& fields) {
  const std::string context = snapshot_context(path);
  validate_fields(grid, fields, context);
  const h5::ErrorSilencer silence;
  const h5::FileImage image = snapshot_image(path + ".tmp", grid, meta, fields, context);
  // No fsync: snapshots are output, not restart state; the rename alone keeps readers from ever
  // seeing a partial file.
  fileutil::replace_file(path, image.bytes.get(), image.size, /*sync=*/false, context);
}

void write_snapshot_block(const std::string& path, const FileBlock& block, const SnapshotMeta& meta,
                          const std::vector<HostField>& fields) {
  const std::string context = snapshot_context(path);
  validate_block(block, context);
  GridShape mine = block.whole;
  mine.nx = block.nx;
  mine.ny = block.ny;
  validate_fields(mine, fields, context);
  const h5::ErrorSilencer silence;
  const std::string tmp = path + ".tmp";
  {
    const h5::AbortRanksOnError collective(block.comm);
    h5::Handle f = h5::create_parallel_file(tmp, block.comm, context);
    write_meta(f.get(), block.whole, meta, context);
    h5::Handle group = h5::create_group(f.get(), "fields", context);
    const h5::Block b{{hsize_t(block.whole.nz), hsize_t(block.whole.ny), hsize_t(block.whole.nx)},
                      {0, hsize_t(block.oy), hsize_t(block.ox)},
                      {hsize_t(block.whole.nz), hsize_t(block.ny), hsize_t(block.nx)}};
    for (const HostField& field : fields)
      h5::write_dataset_block(group.get(), field.name, b, field.data.data(), context);
    h5::check(group.close(), context, "H5Gclose of group fields");
    h5::check(f.close(), context, "H5Fclose (MPI-IO) of " + tmp);
    h5::barrier(block.comm);  // every rank's block is in the file before it is renamed
  }
  // no fsync, as write_snapshot; the rename keeps readers from seeing a partial file
  if (h5::rank_in(block.comm) == 0) fileutil::rename_into_place(tmp, path, context);
}

std::vector<double> read_snapshot_field(const std::string& path, const std::string& name) {
  const std::string context = snapshot_context(path);
  if (!valid_field_name(name)) throw IoError(context + ": invalid field name '" + name + "'");
  const h5::ErrorSilencer silence;
  h5::Handle f = h5::open_file_readonly(path, context);
  h5::Handle group = h5::open_group(f.get(), "fields", context);
  return h5::read_dataset(group.get(), name, context);
}

SnapshotMeta read_snapshot_meta(const std::string& path, GridShape* grid) {
  const std::string context = snapshot_context(path);
  const h5::ErrorSilencer silence;
  h5::Handle f = h5::open_file_readonly(path, context);
  const hid_t root = f.get();
  SnapshotMeta m;
  m.time = h5::read_attr_double(root, "time", context);
  m.cycle = h5::read_attr_double(root, "cycle", context);
  m.phase = h5::read_attr_double(root, "phase", context);
  m.step = long(h5::read_attr_int64(root, "step", context));
  m.plate_z = h5::read_attr_double(root, "plate_z", context);
  m.plate_v = h5::read_attr_double(root, "plate_v", context);
  m.g_eff = h5::read_attr_double(root, "g_eff", context);
  if (grid) {
    grid->nx = int(h5::read_attr_int64(root, "nx", context));
    grid->ny = int(h5::read_attr_int64(root, "ny", context));
    grid->nz = int(h5::read_attr_int64(root, "nz", context));
    grid->dx = h5::read_attr_double(root, "dx", context);
    grid->dy = h5::read_attr_double(root, "dy", context);
    grid->dz = h5::read_attr_double(root, "dz", context);
  }
  return m;
}

}  // namespace granhydro
