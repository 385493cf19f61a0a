// HDF5 snapshots and their XDMF 3 sidecar. Layout (see docs/output.md):
//   /                 attributes time, cycle, phase, step, plate_z, plate_v, g_eff, dx, dy, dz,
//                     nx, ny, nz, config, version, format, format_version
//   /fields/<name>    float64 (nz, ny, nx), C order: i fastest, the solver's host layout
#include "granhydro/io/snapshot.hpp"

#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>

#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {

namespace {

constexpr const char* kSnapshotFormat = "granhydro-snapshot";
constexpr std::int64_t kSnapshotFormatVersion = 1;

std::string snapshot_context(const std::string& path) { return "snapshot " + path; }

// One HDF5 link name: no path separators, so that "/fields/<name>" is exactly one dataset.
bool valid_field_name(const std::string& name) {
  return !name.empty() && name != "." && name.find('/') == std::string::npos;
}

void validate_grid(const GridShape& grid, const std::string& context) {
  if (grid.nx < 1 || grid.ny < 1 || grid.nz < 1) {
    throw IoError(context + ": grid must have at least one cell in each direction (nx, ny, nz = " +
                  std::to_string(grid.nx) + ", " + std::to_string(grid.ny) + ", " + std::to_string(grid.nz) +
                  ")");
  }
}

std::size_t cell_count(const GridShape& grid) {
  return static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) *
         static_cast<std::size_t>(grid.nz);
}

// Everything that can be wrong with the arguments is rejected before a file is touched.
void validate_fields(const GridShape& grid, const std::vector<HostField>& fields,
                     const std::string& context) {
  validate_grid(grid, context);
  const std::size_t n = cell_count(grid);
  std::set<std::string> seen;
  for (const HostField& f : fields) {
    if (!valid_field_name(f.name)) throw IoError(context + ": invalid field name '" + f.name + "'");
    if (!seen.insert(f.name).second) throw IoError(context + ": field '" + f.name + "' given twice");
    if (f.data.size() != n) {
      throw IoError(context + ": field '" + f.name + "' has " + std::to_string(f.data.size()) +
                    " values, expected nz*ny*nx = " + std::to_string(grid.nz) + "*" +
                    std::to_string(grid.ny) + "*" + std::to_string(grid.nx) + " = " + std::to_string(n));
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

void write_fields(hid_t root, const GridShape& grid, const std::vector<HostField>& fields,
                  const std::string& context) {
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

// ---- XDMF --------------------------------------------------------------------------------------

// Shortest text that reads back as the same double, so times and spacings survive the XML.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_xdmf_grid(std::ostream& out, const GridShape& grid, const SeriesEntry& e) {
  const std::string cells =
      std::to_string(grid.nz) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nx);
  // The fields are cell-centred: the CoRectMesh counts nodes, one more than cells per direction.
  const std::string nodes =
      std::to_string(grid.nz + 1) + " " + std::to_string(grid.ny + 1) + " " + std::to_string(grid.nx + 1);
  out << "      <Grid Name=\"" << xml_escape(e.h5_file) << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << exact(e.time) << "\"/>\n"
      << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nodes << "\"/>\n"
      << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "          <DataItem Name=\"Origin\" Format=\"XML\" NumberType=\"Float\" Precision=\"8\" "
         "Dimensions=\"3\">0 0 0</DataItem>\n"
      // XDMF lists the spacing slowest index first: z, y, x.
      << "          <DataItem Name=\"Spacing\" Format=\"XML\" NumberType=\"Float\" Precision=\"8\" "
         "Dimensions=\"3\">"
      << exact(grid.dz) << " " << exact(grid.dy) << " " << exact(grid.dx) << "</DataItem>\n"
      << "        </Geometry>\n";
  for (const std::string& name : e.fields) {
    out << "        <Attribute Name=\"" << xml_escape(name)
        << "\" Center=\"Cell\" AttributeType=\"Scalar\">\n"
        << "          <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << cells
        << "\">" << xml_escape(e.h5_file) << ":/fields/" << xml_escape(name) << "</DataItem>\n"
        << "        </Attribute>\n";
  }
  out << "      </Grid>\n";
}

std::string xdmf_text(const GridShape& grid, const std::vector<SeriesEntry>& entries) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"granhydro\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const SeriesEntry& e : entries) write_xdmf_grid(out, grid, e);
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

void write_text_file(const std::string& file, const std::string& text, const std::string& context) {
  fileutil::write_file(file, text.data(), text.size(), /*sync=*/false, context);
}

}  // namespace

void write_snapshot(const std::string& path, const GridShape& grid, const SnapshotMeta& meta,
                    const std::vector<HostField>& fields) {
  const std::string context = snapshot_context(path);
  validate_fields(grid, fields, context);
  const h5::ErrorSilencer silence;
  const std::string tmp = path + ".tmp";
  try {
    const h5::FileImage image = snapshot_image(tmp, grid, meta, fields, context);
    // No fsync: snapshots are output, not restart state; the rename alone keeps readers from
    // ever seeing a partial file.
    fileutil::write_file(tmp, image.bytes.get(), image.size, /*sync=*/false, context);
    fileutil::rename_into_place(tmp, path, context);
  } catch (...) {
    fileutil::remove_quietly(tmp);
    throw;
  }
}

void write_xdmf_series(const std::string& xmf_path, const GridShape& grid,
                       const std::vector<SeriesEntry>& entries) {
  const std::string context = "XDMF series " + xmf_path;
  validate_grid(grid, context);
  for (const SeriesEntry& e : entries) {
    for (const std::string& name : e.fields) {
      if (!valid_field_name(name)) throw IoError(context + ": invalid field name '" + name + "'");
    }
  }
  const std::string tmp = xmf_path + ".tmp";
  try {
    write_text_file(tmp, xdmf_text(grid, entries), context);
    fileutil::rename_into_place(tmp, xmf_path, context);
  } catch (...) {
    fileutil::remove_quietly(tmp);
    throw;
  }
}

std::vector<double> read_snapshot_field(const std::string& path, const std::string& name) {
  const std::string context = snapshot_context(path);
  if (!valid_field_name(name)) throw IoError(context + ": invalid field name '" + name + "'");
  const h5::ErrorSilencer silence;
  h5::Handle f = h5::open_file_readonly(path, context);
  h5::Handle group = h5::open_group(f.get(), "fields", context);
  return h5::read_dataset(group.get(), name, context);
}

}  // namespace granhydro
