#include "granhydro/parallel/communicator.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#ifdef GRANHYDRO_MPI
#include <mpi.h>
#if __has_include(<mpi-ext.h>)
#include <mpi-ext.h>  // OpenMPI's extensions: MPIX_CUDA_AWARE_SUPPORT, MPIX_Query_cuda_support
#endif
#endif

namespace granhydro {

#ifdef GRANHYDRO_MPI
namespace {
MPI_Comm comm_of(int handle) { return MPI_Comm_f2c(handle); }
bool mpi_running() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  return init && !fin;
}
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}
// MPI counts are ints: a larger message would wrap silently.
int count_of(long n, const char* what) {
  if (n < 0 || n > long(std::numeric_limits<int>::max()))
    throw std::runtime_error(std::string(what) + ": " + std::to_string(n) +
                             " values exceed an MPI message (2^31 - 1); use more ranks");
  return int(n);
}
}  // namespace

Communicator Communicator::world() {
  Communicator c;
  if (!mpi_running()) return c;
  c.handle_ = int(MPI_Comm_c2f(MPI_COMM_WORLD));
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  return c;
}

void Communicator::sum(double* v, int n) const {
  if (handle_ >= 0) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_of(handle_)), "Allreduce");
}
void Communicator::min(double* v, int n) const {
  if (handle_ >= 0) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, comm_of(handle_)), "Allreduce");
}
void Communicator::max(double* v, int n) const {
  if (handle_ >= 0) check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_of(handle_)), "Allreduce");
}

std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const {
  if (handle_ < 0) return mine;
  std::vector<int> counts(size_), offsets(size_);
  int n = count_of(long(mine.size()), "all_gather");
  check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_of(handle_)), "Allgather");
  long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = count_of(total, "gathered array");
    total += counts[r];
  }
  std::vector<double> all(size_t(std::max(total, 1L)));
  check(MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                       comm_of(handle_)),
        "Allgatherv");
  all.resize(size_t(total));
  return all;
}

std::vector<double> Communicator::gather(const std::vector<double>& mine) const {
  if (handle_ < 0) return mine;
  std::vector<int> counts(size_), offsets(size_);
  int n = count_of(long(mine.size()), "gather");
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_of(handle_)), "Gather");
  long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = count_of(total, "gathered array");
    total += counts[r];
  }
  std::vector<double> all(rank_ == 0 ? size_t(std::max(total, 1L)) : 1);
  check(MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                    comm_of(handle_)),
        "Gatherv");
  all.resize(rank_ == 0 ? size_t(total) : 0);
  return all;
}

Communicator::Pending Communicator::post_both(const double* to_lower, const double* to_upper, double* from_lower,
                                              double* from_upper, long n, int lower, int upper, int tag) const {
  Pending p;
  if (handle_ < 0) {  // one rank: its own neighbour on both sides
    std::copy(to_lower, to_lower + n, from_upper);
    std::copy(to_upper, to_upper + n, from_lower);
    return p;
  }
  const int c = count_of(n, "halo message");
  MPI_Request r[4];
  // Tags tell the two directions apart when lower == upper (two ranks along the cut).
  check(MPI_Irecv(from_upper, c, MPI_DOUBLE, upper, 2 * tag, comm_of(handle_), &r[0]), "Irecv");
  check(MPI_Irecv(from_lower, c, MPI_DOUBLE, lower, 2 * tag + 1, comm_of(handle_), &r[1]), "Irecv");
  check(MPI_Isend(to_lower, c, MPI_DOUBLE, lower, 2 * tag, comm_of(handle_), &r[2]), "Isend");
  check(MPI_Isend(to_upper, c, MPI_DOUBLE, upper, 2 * tag + 1, comm_of(handle_), &r[3]), "Isend");
  for (int q = 0; q < 4; ++q) p.request[q] = int(MPI_Request_c2f(r[q]));
  p.count = 4;
  return p;
}

void Communicator::wait(Pending& p) const {
  if (p.count == 0) return;
  MPI_Request r[4];
  const int n = p.count;
  for (int q = 0; q < n; ++q) r[q] = MPI_Request_f2c(p.request[q]);
  p.count = 0;
  check(MPI_Waitall(n, r, MPI_STATUSES_IGNORE), "Waitall");
}

void Communicator::barrier() const {
  if (handle_ >= 0) check(MPI_Barrier(comm_of(handle_)), "Barrier");
}

Communicator Communicator::split(int colour) const {
  if (handle_ < 0) return *this;
  MPI_Comm part;
  check(MPI_Comm_split(comm_of(handle_), colour, rank_, &part), "Comm_split");
  Communicator c;
  c.handle_ = int(MPI_Comm_c2f(part));  // kept for the program's life (a handful per run)
  MPI_Comm_rank(part, &c.rank_);
  MPI_Comm_size(part, &c.size_);
  return c;
}

namespace {
// GRANHYDRO_MPI_DEVICE_BUFFERS=1 or 0 when set; -1 otherwise.
int device_buffers_override() {
  const char* v = std::getenv("GRANHYDRO_MPI_DEVICE_BUFFERS");
  if (v == nullptr) return -1;
  const std::string s = v;
  return s == "1" ? 1 : s == "0" ? 0 : -1;  // anything else: detected
}
}  // namespace

bool Communicator::accepts_device_memory() {
  const int forced = device_buffers_override();
  if (forced >= 0) return forced == 1;
#if defined(MPIX_CUDA_AWARE_SUPPORT) && MPIX_CUDA_AWARE_SUPPORT
  return MPIX_Query_cuda_support() == 1;  // built for CUDA, and CUDA found at run time
#else
  return false;
#endif
}

int Communicator::ranks_on_node() const {
  if (handle_ < 0) return 1;
  MPI_Comm node;
  check(MPI_Comm_split_type(comm_of(handle_), MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node), "Comm_split_type");
  int n = 1;
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
  return n;
}

void Communicator::abort(int code) const {
  if (handle_ >= 0 && size_ > 1) MPI_Abort(comm_of(handle_), code);
}

MpiSession::MpiSession(int* argc, char*** argv) {
  int init = 0;
  MPI_Initialized(&init);
  if (!init) MPI_Init(argc, argv);
}
MpiSession::~MpiSession() {
  int fin = 0;
  MPI_Finalized(&fin);
  if (!fin) MPI_Finalize();
}
bool MpiSession::built_with_mpi() { return true; }

#else  // one rank: every collective is the identity

Communicator Communicator::world() { return Communicator(); }
void Communicator::sum(double*, int) const {}
void Communicator::min(double*, int) const {}
void Communicator::max(double*, int) const {}
std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const { return mine; }
std::vector<double> Communicator::gather(const std::vector<double>& mine) const { return mine; }
Communicator::Pending Communicator::post_both(const double* to_lower, const double* to_upper, double* from_lower,
                                              double* from_upper, long n, int, int, int) const {
  std::copy(to_lower, to_lower + n, from_upper);
  std::copy(to_upper, to_upper + n, from_lower);
  return Pending();
}
void Communicator::wait(Pending&) const {}
void Communicator::barrier() const {}
Communicator Communicator::split(int) const { return *this; }
int Communicator::ranks_on_node() const { return 1; }
bool Communicator::accepts_device_memory() { return false; }
void Communicator::abort(int) const {}
MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() {}
bool MpiSession::built_with_mpi() { return false; }

#endif

}  // namespace granhydro
