#pragma once
// HDF5 snapshots of the fields (C API) with an XDMF sidecar per series, so ParaView/VisIt open
// them. Fields arrive as host arrays; this layer knows nothing of Kokkos.
#include <string>
#include <vector>

#include "granhydro/io/io_error.hpp"

namespace granhydro {

struct GridShape {
  int nx = 1, ny = 1, nz = 1;          // interior cells
  double dx = 1, dy = 1, dz = 1;       // spacing; cell (i,j,k) has centre ((i+1/2)dx, (j+1/2)dy, (k+1/2)dz)
};

// One cell-centred scalar field, nz*ny*nx values, index (k*ny + j)*nx + i (i fastest).
struct HostField {
  std::string name;  // dataset name, e.g. "nu", "ux", "T", "p", "Ma", "dpdx", "dpdz"
  std::vector<double> data;
};

struct SnapshotMeta {
  double time = 0;      // simulation time (sqrt(sigma/g))
  double cycle = 0;     // f t: plate cycles since t = 0 (ft = 0 is the plate's lowest point)
  double phase = 0;     // ft mod 1
  long step = 0;
  double plate_z = 0;   // plate height in the lab frame, A (1 - cos 2 pi f t)
  double plate_v = 0;   // plate velocity in the lab frame
  double g_eff = 0;     // effective gravity in the container frame
  std::string config;   // resolved configuration (TOML text)
  std::string version;  // granhydro version string
};

// Write one snapshot: datasets /fields/<name> of shape (nz, ny, nx) and the attributes of meta on
// the root group (time, cycle, phase, step, plate_z, plate_v, g_eff, config, version, dx, dy, dz).
// Written to path + ".tmp" and renamed, so a reader never sees half a file. Throws IoError.
void write_snapshot(const std::string& path, const GridShape& grid, const SnapshotMeta& meta,
                    const std::vector<HostField>& fields);

// One entry of an XDMF time series: the .h5 file (relative to the .xmf), its time, its fields.
struct SeriesEntry {
  std::string h5_file;
  double time = 0;
  std::vector<std::string> fields;
};

// (Re)write the XDMF 3 sidecar for a whole series: a temporal collection of 3D CoRectMesh grids
// (ORIGIN_DXDYDZ geometry, cell-centred attributes pointing at the HDF5 datasets). Throws IoError.
void write_xdmf_series(const std::string& xmf_path, const GridShape& grid,
                       const std::vector<SeriesEntry>& entries);

// Read a field of a snapshot back (for tests and tools). Throws IoError.
std::vector<double> read_snapshot_field(const std::string& path, const std::string& name);

}  // namespace granhydro
