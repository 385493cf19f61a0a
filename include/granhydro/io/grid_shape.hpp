#pragma once
// The shape of a uniform grid as io/ sees it: cell counts and spacings, nothing of the solver.
#include <string>

#include "granhydro/io/io_error.hpp"

namespace granhydro {

struct GridShape {
  int nx = 1, ny = 1, nz = 1;     // interior cells
  double dx = 1, dy = 1, dz = 1;  // spacing; cell (i,j,k) has centre ((i+1/2)dx, (j+1/2)dy, (k+1/2)dz)
};

// One HDF5 link name: no path separators, so that "/fields/<name>" is exactly one dataset.
inline bool valid_field_name(const std::string& name) {
  return !name.empty() && name != "." && name.find('/') == std::string::npos;
}

inline void validate_grid(const GridShape& grid, const std::string& context) {
  if (grid.nx < 1 || grid.ny < 1 || grid.nz < 1) {
    throw IoError(context + ": grid must have at least one cell in each direction (nx, ny, nz = " +
                  std::to_string(grid.nx) + ", " + std::to_string(grid.ny) + ", " + std::to_string(grid.nz) + ")");
  }
}

}  // namespace granhydro
