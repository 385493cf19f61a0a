// Parallel HDF5 through MPI-IO (see io/hdf5_parallel.hpp). hdf5.h of a parallel build defines
// H5_HAVE_PARALLEL and includes <mpi.h>; a serial HDF5 compiles the stubs at the end.
#include "granhydro/io/hdf5_parallel.hpp"

#include <cstdio>
#include <cstdlib>

namespace granhydro {
bool block_writes_available() { return h5::parallel_available(); }
}  // namespace granhydro

namespace granhydro::h5 {

#ifdef H5_HAVE_PARALLEL

bool parallel_available() { return true; }

namespace {
[[noreturn]] void abort_ranks(const std::string& message, int comm) {
  std::fprintf(stderr, "granhydro: error: %s\n  (in a file written by every rank together: ending them all)\n",
               message.c_str());
  std::fflush(stderr);
  MPI_Abort(comm < 0 ? MPI_COMM_WORLD : MPI_Comm_f2c(comm), 1);
  std::abort();  // MPI_Abort does not return
}
}  // namespace

AbortRanksOnError::AbortRanksOnError(int comm) { set_failure_hook(&abort_ranks, comm); }
AbortRanksOnError::~AbortRanksOnError() { set_failure_hook(nullptr, -1); }

void barrier(int comm) {
  if (comm >= 0) MPI_Barrier(MPI_Comm_f2c(comm));
}

Handle create_parallel_file(const std::string& file, int comm, const std::string& context, hsize_t userblock) {
  const MPI_Comm c = MPI_Comm_f2c(comm);
  Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, context, "H5Pcreate(file access)");
  check(H5Pset_fapl_mpio(fapl.get(), c, MPI_INFO_NULL), context, "H5Pset_fapl_mpio");
  // Every rank makes the same metadata calls; HDF5 then writes the metadata once, collectively.
  check(H5Pset_coll_metadata_write(fapl.get(), true), context, "H5Pset_coll_metadata_write");
  Handle fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, context, "H5Pcreate(file create)");
  if (userblock > 0) check(H5Pset_userblock(fcpl.get(), userblock), context, "H5Pset_userblock");
  return checked(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, context,
                 "H5Fcreate (MPI-IO) of " + file);
}

void write_dataset_block(hid_t loc, const std::string& name, const Block& b, const double* data,
                         const std::string& context) {
  const std::string what = "dataset " + name;
  const int rank = static_cast<int>(b.whole.size());
  if (b.offset.size() != b.whole.size() || b.count.size() != b.whole.size()) {
    fail(context, what + ": block of the wrong rank");
  }
  for (int d = 0; d < rank; ++d) {
    if (b.offset[d] + b.count[d] > b.whole[d]) fail(context, what + ": block outside the dataset");
  }
  Handle file_space =
      checked(H5Screate_simple(rank, b.whole.data(), nullptr), H5Sclose, context, "H5Screate_simple for " + what);
  // No fill: every value is written by some rank, and filling first would write the file twice.
  Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, context, "H5Pcreate(dataset create)");
  check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), context, "H5Pset_fill_time");
  Handle dset =
      checked(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, file_space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
              H5Dclose, context, "H5Dcreate of " + what);
  Handle mem_space =
      checked(H5Screate_simple(rank, b.count.data(), nullptr), H5Sclose, context, "H5Screate_simple for " + what);
  hsize_t n = 1;
  for (hsize_t c : b.count) n *= c;
  if (n == 0) {
    check(H5Sselect_none(file_space.get()), context, "H5Sselect_none for " + what);
    check(H5Sselect_none(mem_space.get()), context, "H5Sselect_none for " + what);
  } else {
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, b.offset.data(), nullptr, b.count.data(), nullptr),
          context, "H5Sselect_hyperslab for " + what);
  }
  Handle dxpl = checked(H5Pcreate(H5P_DATASET_XFER), H5Pclose, context, "H5Pcreate(transfer)");
  check(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), context, "H5Pset_dxpl_mpio");
  check(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), dxpl.get(), data), context,
        "H5Dwrite (collective) of " + what);
  check(dset.close(), context, "H5Dclose of " + what);
}

int rank_in(int comm) {
  if (comm < 0) return 0;  // no communicator: one rank
  int rank = 0;
  MPI_Comm_rank(MPI_Comm_f2c(comm), &rank);
  return rank;
}

std::uint64_t sum_over_ranks(std::uint64_t v, int comm) {
  if (comm < 0) return v;
  std::uint64_t total = 0;
  MPI_Allreduce(&v, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_Comm_f2c(comm));
  return total;
}

#else  // a serial HDF5

namespace {
[[noreturn]] void not_built(const std::string& context) {
  throw IoError(context + ": this build's HDF5 is serial; collective writes need a parallel HDF5");
}
}  // namespace

bool parallel_available() { return false; }
AbortRanksOnError::AbortRanksOnError(int) {}
AbortRanksOnError::~AbortRanksOnError() {}
void barrier(int) {}
Handle create_parallel_file(const std::string&, int, const std::string& context, hsize_t) { not_built(context); }
void write_dataset_block(hid_t, const std::string&, const Block&, const double*, const std::string& context) {
  not_built(context);
}
int rank_in(int) { return 0; }
std::uint64_t sum_over_ranks(std::uint64_t v, int) { return v; }

#endif

}  // namespace granhydro::h5
