#pragma once
// A whole run (a campaign): the simulation stepped to its end with snapshots at plate phases or
// step counts, history and cycle rows, periodic checkpoints, progress lines and a final summary.
// This header is the seam between the host program and the device code: it names no Kokkos type,
// so src/app/ is compiled by the host compiler alone.
#include <csignal>
#include <string>

#include "granhydro/config/run_config.hpp"
#include "granhydro/io/checkpoint.hpp"

namespace granhydro {

struct CampaignOptions {
  bool quiet = false;  // no progress lines
  // Polled after every step: non-zero asks for a checkpoint and a stop (the signal's number).
  const volatile std::sig_atomic_t* stop_request = nullptr;
  // Updated after every checkpoint written, so a caller that catches an exception can still say
  // where the last good one is.
  std::string* last_checkpoint = nullptr;
  // The command a stopped campaign tells the user to continue with; empty: `granhydro run
  // --restart <its checkpoint>` (a sweep names its own command instead).
  std::string resume_hint;
  // The ranks of an MPI run (mpirun -n N): the horizontal plane is cut into ranks_x x ranks_y
  // blocks (0: chosen, parallel/decomposition.hpp). Rank 0 writes the text files and lines; the
  // HDF5 files are written by every rank (parallel HDF5) or by rank 0. One rank: ignored.
  int ranks_x = 0, ranks_y = 0;
  // Where `restart` was read from: one read without its conserved values (read_checkpoint_meta,
  // a decomposed run with parallel HDF5) gives each rank its own block from this file.
  std::string restart_path;
};

enum class CampaignEnd { finished, wall_limit, stop_request };

struct CampaignResult {
  CampaignEnd end = CampaignEnd::finished;
  int signal = 0;  // the stop request's value
};

// Runs cfg from its initial state, or continues `restart` (its state, counters and schedule), in
// cfg.output.dir, which the caller has prepared. Throws SolverError, IoError, std::bad_alloc.
CampaignResult run_campaign(const SimConfig& cfg, const CheckpointState* restart, const CampaignOptions& opt);

}  // namespace granhydro
