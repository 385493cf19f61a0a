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
// lent). The exchange does not overlap the interior fluxes.
#include "granhydro/boundary/halo.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"

namespace granhydro {

class BlockHalo final : public HaloExchange {
 public:
  BlockHalo(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z);
  void exchange(const Array4& a) const override;
  // Whether MPI gets the (device) buffers themselves, or host copies of them.
  bool direct() const { return direct_; }

 private:
  using Buffer = Kokkos::View<double*, ExecSpace::memory_space>;
  void exchange_cut(const Array4& a, int dir) const;  // dir 0 or 1, cut across ranks

  Grid grid_;
  Decomposition decomposition_;
  Communicator comm_;
  PeriodicHalo local_;  // the directions that are not cut
  bool direct_;
  mutable Buffer send_, recv_;
  mutable HostMirror<Buffer> send_host_, recv_host_;
};

}  // namespace granhydro
