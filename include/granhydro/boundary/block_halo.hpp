#pragma once
// The ghost exchange of a decomposed run (parallel/decomposition.hpp): the x and y ghosts of a
// block are its neighbours' edge cells, sent over the communicator; a direction that is not cut
// (one rank along it) and z, when periodic, wrap locally as PeriodicHalo does. x goes first over
// the block's y and z extents, then y over the whole x extent, ghosts included, so the corner
// ghosts hold the diagonal neighbour's cells as a serial run's do.
//
// The two edge slabs of a cut direction are packed into one buffer, exchanged with both
// neighbours at once (non-blocking sends and receives, one wait) and unpacked. The buffers go to
// MPI as they are when MPI can read them: always on host backends (OpenMP, Serial), and on a GPU
// when the MPI is CUDA-aware (Communicator::accepts_device_memory); otherwise they are staged
// through host copies, which any MPI takes. Only the host backends' path has been run (no GPU
// lent).
//
// begin() packs and posts the messages of every cut direction at once and returns; the caller
// computes the faces that need none of their ghosts (mesh/halo_split.hpp) while they travel, and
// finish() waits and unpacks. With both directions cut the x slabs then cover only the interior
// rows in y, the y slabs only the interior columns in x, and the corners (whose cells belong to
// the diagonal neighbour) follow in a second, small round: the x slabs of the y ghost rows just
// filled, gx x gy x NZ cells a side. Each corner ends with the same cell of the same diagonal
// neighbour as after exchange(), so the ghosts are bitwise the same. finish() then does the
// local wraps of the ghost columns that arrived; begin() did those of the others
// (mesh/halo_split.hpp: columns_on_time). GRANHYDRO_HALO_OVERLAP=0 makes begin() the whole
// exchange (for measuring what the overlap saves; docs/performance.md).
#include "granhydro/boundary/halo.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"

namespace granhydro {

class BlockHalo final : public HaloExchange {
 public:
  BlockHalo(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z);
  void exchange(const Array4& a) const override;
  bool begin(const Array4& a) const override;
  void finish(const Array4& a) const override;
  bool late(int dir) const override { return pending_ && dir < 2 && cut(dir); }
  // Whether MPI gets the (device) buffers themselves, or host copies of them.
  bool direct() const { return direct_; }

 private:
  using Buffer = Kokkos::View<double*, ExecSpace::memory_space>;
  // The two edge slabs of direction dir (0 or 1) over rows [o1_first, o1_first + o1_count) of
  // the other horizontal direction and every z, in flight between post() and complete().
  struct Messages {
    int dir = 0, o1_first = 0, o1_count = 0;
    long count = 0;  // values in one slab
    Communicator::Pending pending;
    Buffer send, recv;
    HostMirror<Buffer> send_host, recv_host;
  };
  bool cut(int dir) const;  // across ranks, with ghosts
  void post(const Array4& a, Messages& m, int dir, int o1_first, int o1_count, int tag) const;  // pack, send
  void complete(const Array4& a, Messages& m) const;                                            // wait, unpack
  void exchange_cut(const Array4& a, int dir) const;  // the whole edge slabs of dir, now
  void exchange_corners(const Array4& a) const;       // both cut: the x slabs of the y ghost rows

  Grid grid_;
  Decomposition decomposition_;
  Communicator comm_;
  PeriodicHalo local_;  // the directions that are not cut
  bool direct_;
  bool overlap_;
  mutable bool pending_ = false;
  mutable Messages messages_[4];  // x, y, and the low and high corner rows
};

}  // namespace granhydro
