#pragma once
// The ranks of a run and what they do together: reductions, gathers and neighbour exchanges of
// host buffers. Built with MPI (GRANHYDRO_MPI) it wraps an MPI communicator; without, it is one
// rank and every operation is the identity, so the solver has one code path for both builds.
// Host code: no Kokkos and no <mpi.h> here (the handle is MPI's Fortran integer), so the kernels
// and the app include it without seeing MPI.
#include <vector>

namespace granhydro {

class Communicator {
 public:
  Communicator() = default;  // one rank: the serial run, or a rank's own view of itself
  // Every rank of the program (MPI_COMM_WORLD); one rank in a build without MPI or when MPI was
  // never initialised (parallel::MpiSession).
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  // MPI_Comm_c2f of the communicator, for libraries that take one (parallel HDF5); -1 without MPI.
  int fortran_handle() const { return handle_; }

  // In place, over every rank; the result is the same on all of them.
  void sum(double* v, int n) const;
  void min(double* v, int n) const;
  void max(double* v, int n) const;
  double sum(double x) const {
    sum(&x, 1);
    return x;
  }
  double min(double x) const {
    min(&x, 1);
    return x;
  }
  // Every rank's values, concatenated in rank order, on every rank.
  std::vector<double> all_gather(const std::vector<double>& mine) const;
  // The same on rank 0 only (the others get nothing): what an output written by rank 0 needs,
  // without the whole array on every rank.
  std::vector<double> gather(const std::vector<double>& mine) const;
  // Both sides of a halo, non-blocking: to_lower goes to `lower` and the message from `upper`
  // lands in from_upper, to_upper to `upper` and `lower`'s in from_lower; n values each; `lower`
  // and `upper` may be the same rank, or this one; `tag` tells the exchanges in flight apart.
  // post_both starts them and returns; the four buffers belong to MPI until wait(p) has
  // returned. Without MPI (or on one rank) post_both copies at once and wait does nothing.
  struct Pending {
    int request[4] = {-1, -1, -1, -1};  // MPI_Request_c2f of the receives and sends
    int count = 0;
  };
  Pending post_both(const double* to_lower, const double* to_upper, double* from_lower, double* from_upper, long n,
                    int lower, int upper, int tag) const;
  void wait(Pending& p) const;
  void barrier() const;
  // Whether the MPI library takes device (GPU) memory in its calls: a CUDA-aware OpenMPI (asked
  // with MPIX_Query_cuda_support), or as the environment says (GRANHYDRO_MPI_DEVICE_BUFFERS=1 or
  // 0 overrides the detection; other values are ignored). False without MPI.
  static bool accepts_device_memory();
  // How many ranks of this communicator share this rank's node (its memory); collective. 1
  // without MPI.
  int ranks_on_node() const;
  // The ranks with the same `colour`, in rank order, as a communicator of their own (MPI_Comm_split;
  // collective over this one). Without MPI: this rank alone.
  Communicator split(int colour) const;
  // End every rank of the program after a failure on this one (MPI_Abort); a no-op with one rank.
  void abort(int code) const;

 private:
  int handle_ = -1;  // MPI_Comm_c2f of the communicator; -1: one rank, no MPI
  int rank_ = 0, size_ = 1;
};

// MPI_Init on construction, MPI_Finalize on destruction, in main(); nothing without MPI.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static bool built_with_mpi();
};

}  // namespace granhydro
