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

// Throws IoError for a missing, truncated or corrupt file, naming the path and what is wrong.
CheckpointState read_checkpoint(const std::string& path);

}  // namespace granhydro
