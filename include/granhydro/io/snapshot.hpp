#pragma once
// HDF5 snapshots of the fields (C API); io/xdmf_series.hpp writes the sidecar that lets ParaView
// and VisIt open a series. Fields arrive as host arrays; this layer knows nothing of Kokkos.
#include <string>
#include <vector>

#include "granhydro/io/grid_shape.hpp"
#include "granhydro/io/io_error.hpp"

namespace granhydro {

// One cell-centred scalar field, nz*ny*nx values, index (k*ny + j)*nx + i (i fastest).
struct HostField {
  std::string name;  // dataset name, e.g. "nu", "ux", "T", "p", "Ma", "dpdx", "dpdz"
  std::vector<double> data;
};

struct SnapshotMeta {
  double time = 0;   // simulation time (sqrt(sigma/g))
  double cycle = 0;  // f t: plate cycles since t = 0 (ft = 0 is the plate's lowest point)
  double phase = 0;  // ft mod 1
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

// The same file written by every rank of block.comm together (parallel HDF5; collective): each
// field holds this rank's block (nz, block.ny, block.nx); meta is the same on every rank. Throws
// IoError (and, in a build without parallel HDF5, always).
void write_snapshot_block(const std::string& path, const FileBlock& block, const SnapshotMeta& meta,
                          const std::vector<HostField>& fields);

// Read a field of a snapshot back (for tests and tools). Throws IoError.
std::vector<double> read_snapshot_field(const std::string& path, const std::string& name);

// Read a snapshot's grid and its numeric attributes (time, cycle, phase, step, plate_z, plate_v,
// g_eff; config and version are left empty). Throws IoError.
SnapshotMeta read_snapshot_meta(const std::string& path, GridShape* grid);

}  // namespace granhydro
