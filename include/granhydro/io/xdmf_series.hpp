#pragma once
// The XDMF 3 sidecar of a snapshot series, rewritten whole after each snapshot.
#include <string>
#include <vector>

#include "granhydro/io/grid_shape.hpp"
#include "granhydro/io/io_error.hpp"

namespace granhydro {

// One entry of an XDMF time series: the .h5 file (relative to the .xmf), its time, its fields.
struct SeriesEntry {
  std::string h5_file;
  double time = 0;
  std::vector<std::string> fields;
};

// (Re)write the XDMF 3 sidecar for a whole series: a temporal collection of 3D CoRectMesh grids
// (ORIGIN_DXDYDZ geometry, cell-centred attributes pointing at the HDF5 datasets). Throws IoError.
void write_xdmf_series(const std::string& xmf_path, const GridShape& grid, const std::vector<SeriesEntry>& entries);

}  // namespace granhydro
