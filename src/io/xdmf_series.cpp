// The XDMF 3 sidecar of a snapshot series (docs/output.md): ParaView and VisIt open the .xmf and
// read the fields from the HDF5 files it points at.
#include "granhydro/io/xdmf_series.hpp"

#include <cstdio>
#include <sstream>

#include "granhydro/io/durable_file.hpp"

namespace granhydro {

namespace {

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
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_xdmf_grid(std::ostream& out, const GridShape& grid, const SeriesEntry& e) {
  const std::string cells = std::to_string(grid.nz) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nx);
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
    out << "        <Attribute Name=\"" << xml_escape(name) << "\" Center=\"Cell\" AttributeType=\"Scalar\">\n"
        << "          <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << cells << "\">"
        << xml_escape(e.h5_file) << ":/fields/" << xml_escape(name) << "</DataItem>\n"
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

}  // namespace

void write_xdmf_series(const std::string& xmf_path, const GridShape& grid, const std::vector<SeriesEntry>& entries) {
  const std::string context = "XDMF series " + xmf_path;
  validate_grid(grid, context);
  for (const SeriesEntry& e : entries) {
    for (const std::string& name : e.fields) {
      if (!valid_field_name(name)) throw IoError(context + ": invalid field name '" + name + "'");
    }
  }
  fileutil::replace_file(xmf_path, xdmf_text(grid, entries), /*sync=*/false, context);
}

}  // namespace granhydro
