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

// One rank's block of a grid that several ranks write into one file together (io/hdf5_parallel):
// the whole grid, where the block starts in it and its extent (z is never cut), and the writing
// ranks (MPI_Comm_c2f of their communicator).
struct FileBlock {
  GridShape whole;
  int ox = 0, oy = 0;
  int nx = 1, ny = 1;
  int comm = -1;
};

// Whether this build can write files by blocks (write_snapshot_block, write_checkpoint_block):
// built against a parallel HDF5. Otherwise a decomposed run gathers its output onto one rank.
bool block_writes_available();

inline void validate_block(const FileBlock& b, const std::string& context) {
  validate_grid(b.whole, context);
  if (b.ox < 0 || b.oy < 0 || b.nx < 0 || b.ny < 0 || b.ox + b.nx > b.whole.nx || b.oy + b.ny > b.whole.ny) {
    throw IoError(context + ": block at (" + std::to_string(b.ox) + ", " + std::to_string(b.oy) + ") of " +
                  std::to_string(b.nx) + " x " + std::to_string(b.ny) + " cells is not inside the " +
                  std::to_string(b.whole.nx) + " x " + std::to_string(b.whole.ny) + " grid");
  }
}

}  // namespace granhydro
