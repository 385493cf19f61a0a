#pragma once
// The memory a run needs, estimated before anything is allocated or written, and what the machine
// can give: a grid that cannot fit is refused (exit code 2) instead of dying in an allocation.
#include <string>

#include "granhydro/config/run_config.hpp"

namespace granhydro {

struct MemoryEstimate {
  double fields = 0;  // bytes of the solver's arrays (Fields: U, U0, W, face fluxes; ghosts included)
  double host = 0;    // peak bytes of host buffers (initial state, checkpoint and snapshot images)
  double total = 0;   // what must fit in host memory: host, plus fields on host backends (OpenMP, Serial)
};

// One rank's part of a decomposed run (the defaults: one rank, the whole grid).
struct RankShare {
  int nx = 0, ny = 0;         // the layout's largest block (0: the whole grid)
  bool whole_outputs = true;  // output gathered onto rank 0 and the whole checkpoint read by every
                              // rank (a serial HDF5); false: each rank writes and reads its block
  int ranks_on_node = 1;      // ranks sharing this node's memory
};

// For one rank; with several ranks on a node, what the node must hold is ranks_on_node times it
// (an upper bound where only rank 0 gathers the outputs).
MemoryEstimate estimate_memory(const SimConfig& c, bool restart = false, const RankShare& share = {});

struct AvailableMemory {
  double bytes = -1;         // < 0: unknown (nothing is refused then)
  std::string source;        // where the number came from, for messages
  bool per_process = false;  // bytes is this process's own limit (RLIMIT_AS), not the node's
};

// Memory this process can still allocate: the smallest of /proc/meminfo's MemAvailable (else
// sysconf's available pages), the cgroup's memory.max - memory.current, and RLIMIT_AS minus the
// address space in use. The environment variable GRANHYDRO_MEMORY_AVAILABLE (bytes) replaces it.
// node_only: without the per-process limit (RLIMIT_AS).
AvailableMemory available_memory(bool node_only = false);

// "1.5 GiB"
std::string memory_text(double bytes);

// Throws ConfigError when the grid overflows the kernels' index types or the estimate exceeds the
// available memory (this node's, for all of its ranks); the message gives both numbers.
// `restart`: the checkpoint's state is held too.
void check_memory(const SimConfig& c, bool restart = false, const RankShare& share = {});

}  // namespace granhydro
