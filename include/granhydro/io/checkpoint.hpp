#pragma once
// Checkpoints: the full conserved state and every scalar the time loop carries, so that a restarted
// run continues bit for bit. Written under a temporary name, fsync'ed and renamed: a kill at any
// moment leaves the last good checkpoint intact.
#include <map>
#include <string>
#include <vector>

#include "granhydro/io/snapshot.hpp"

namespace granhydro {

struct CheckpointState {
  GridShape grid;
  int nvar = 5;                   // conserved variables n, n ux, n uy, n uz, E
  std::vector<double> conserved;  // nvar*nz*ny*nx, index ((v*nz + k)*ny + j)*nx + i
  double time = 0;
  long step = 0;
  double dt = 0;                          // the last step taken (the growth cap starts from it)
  std::map<std::string, double> scalars;  // counters and accumulators (floor mass, cap hits, ...)
  std::string config;                     // resolved configuration (TOML text)
  std::string version;
};

// Throws IoError. The file at `path` is replaced only once the new one is complete and synced.
void write_checkpoint(const std::string& path, const CheckpointState& s);

// The same file written by every rank of block.comm together (parallel HDF5; collective): s is
// the same on every rank except s.conserved, which holds this rank's block only (nvar, nz,
// block.ny, block.nx), and s.grid is the whole grid. The file, its checksum and its bytes per
// dataset are those write_checkpoint gives for the whole state. Throws IoError (and, in a build
// without parallel HDF5, always).
void write_checkpoint_block(const std::string& path, const FileBlock& block, const CheckpointState& s);

// A restart of a decomposed run reads in two steps, on every rank of `comm` (MPI_Comm_c2f; < 0:
// one rank) together, so that no rank holds more than its block of the state:
// 1. everything but the conserved values (s.conserved left empty): rank 0 checks the file's
//    header and hash, the verdict is shared, and every rank reads the attributes;
// 2. this rank's block of the conserved values into s.conserved (nvar, nz, block.ny, block.nx),
//    the state checksum verified over the whole array from every rank's part.
// Each throws IoError on every rank or on none. Needs a parallel HDF5 build for more than one rank
// (block_writes_available(): the sums over ranks go through its MPI).
CheckpointState read_checkpoint_meta(const std::string& path, int comm);
void read_checkpoint_block(const std::string& path, const FileBlock& block, CheckpointState& s);

// Throws IoError for a missing, truncated or corrupt file, naming the path and what is wrong.
CheckpointState read_checkpoint(const std::string& path);

}  // namespace granhydro
