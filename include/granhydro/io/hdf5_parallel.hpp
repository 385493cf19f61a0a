#pragma once
// Parallel HDF5 (MPI-IO): one file written by every rank of a communicator together, each rank
// its own block of every dataset, so a decomposed run writes the serial writers' layout without
// gathering the fields onto one rank. Only in a build against a parallel HDF5 (H5_HAVE_PARALLEL:
// Debian's libhdf5-openmpi-dev with the `mpi` preset); elsewhere available() is false and the
// rest throws IoError. Communicators are MPI's Fortran handles (MPI_Comm_c2f), as in
// parallel/communicator.hpp, so this header does not need <mpi.h>.
#include <cstdint>
#include <string>
#include <vector>

#include "granhydro/io/hdf5_util.hpp"

namespace granhydro::h5 {

// Whether this build can write files collectively.
bool parallel_available();

// Create (truncate) `file` on every rank of `comm` together, for MPI-IO (collective metadata
// writes, so every rank must make the same attribute and dataset calls with the same values).
Handle create_parallel_file(const std::string& file, int comm, const std::string& context, hsize_t userblock = 0);

// This rank's part of a dataset: the whole shape, and the offset and extent of its block in each
// dimension (C order). A rank may own nothing (count 0 in some dimension).
struct Block {
  std::vector<hsize_t> whole, offset, count;
};

// Collective: every rank of the file's communicator creates the float64 dataset `name` of shape
// b.whole (contiguous, little-endian IEEE, as write_dataset) and writes its own block from
// `data` (its values in C order, count[0]*count[1]*... of them).
void write_dataset_block(hid_t loc, const std::string& name, const Block& b, const double* data,
                         const std::string& context);

// For its lifetime, an HDF5 failure on this rank ends every rank of `comm` (MPI_Abort, exit code
// 1, the message on stderr) instead of throwing: around the collective part of a write, where
// one rank's exception would leave the others in a collective call. A no-op in a serial build.
class AbortRanksOnError {
 public:
  explicit AbortRanksOnError(int comm);
  ~AbortRanksOnError();
  AbortRanksOnError(const AbortRanksOnError&) = delete;
  AbortRanksOnError& operator=(const AbortRanksOnError&) = delete;
};

// Every rank of `comm` waits for the others (MPI_Barrier); nothing for comm < 0.
void barrier(int comm);

// This rank's number in `comm` (0 for comm < 0, no communicator, and in a serial HDF5's build).
int rank_in(int comm);

// The sum (mod 2^64) of one value from every rank of `comm`: for checksums of distributed data
// and for agreeing on a verdict. v itself for comm < 0 and in a serial HDF5's build.
std::uint64_t sum_over_ranks(std::uint64_t v, int comm);

}  // namespace granhydro::h5
