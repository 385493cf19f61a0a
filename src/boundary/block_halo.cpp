#include "granhydro/boundary/block_halo.hpp"

#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

// Copy between the ghost-width slab of direction dir starting at array index `first` and a flat
// buffer (pack: slab -> buffer; unpack: buffer -> slab), over the full extent of the other two
// array directions. Buffer order: var, other0, other1, position in the slab (fastest).
struct SlabCopy {
  Array4 a;
  Kokkos::View<double*, ExecSpace::memory_space> buf;
  int dir, first, gh;
  int e0, e1;  // extents of the two other array directions, slowest first
  bool pack;

  KOKKOS_INLINE_FUNCTION void operator()(const long idx) const {
    long r = idx;
    const int g = int(r % gh);
    r /= gh;
    const int o1 = int(r % e1);
    r /= e1;
    const int o0 = int(r % e0);
    const int v = int(r / e0);
    const int c = first + g;
    double& cell = dir == 0 ? a(v, o0, o1, c) : a(v, o0, c, o1);
    if (pack)
      buf(idx) = cell;
    else
      cell = buf(idx);
  }
};

}  // namespace

BlockHalo::BlockHalo(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z)
    : grid_(block),
      decomposition_(d),
      comm_(comm),
      local_(block, periodic_z, d.ranks_x == 1, d.ranks_y == 1),
      direct_(kHostMemory || Communicator::accepts_device_memory()) {}

void BlockHalo::exchange_cut(const Array4& a, int dir) const {
  const int nvar = int(a.extent(0));
  const int n = dir == 0 ? grid_.nx : grid_.ny, gh = dir == 0 ? grid_.gx : grid_.gy;
  const int e0 = grid_.NZ(), e1 = dir == 0 ? grid_.NY() : grid_.NX();
  const long count = long(nvar) * e0 * e1 * gh;  // one slab
  if (long(send_.extent(0)) < 2 * count) {
    send_ = Buffer("halo_send", 2 * count);
    recv_ = Buffer("halo_recv", 2 * count);
    if (!direct_) {
      send_host_ = Kokkos::create_mirror_view(send_);
      recv_host_ = Kokkos::create_mirror_view(recv_);
    }
  }
  const Decomposition& d = decomposition_;
  const int lower = dir == 0 ? d.rank_at(d.cx() - 1, d.cy()) : d.rank_at(d.cx(), d.cy() - 1);
  const int upper = dir == 0 ? d.rank_at(d.cx() + 1, d.cy()) : d.rank_at(d.cx(), d.cy() + 1);
  using Range = std::pair<long, long>;
  const Range low(0L, count), high(count, 2 * count), both(0L, 2 * count);
  // Buffer halves: [0, count) the lower side's slab, [count, 2 count) the upper side's.
  // Sent: the lowest interior slab [gh, 2 gh) down, the highest [n, n + gh) up. Received: the
  // lower block's highest into the ghosts [0, gh), the upper block's lowest into [n + gh, n + 2 gh).
  Kokkos::parallel_for("halo_pack", Policy(0, count),
                       SlabCopy{a, Kokkos::subview(send_, low), dir, gh, gh, e0, e1, true});
  Kokkos::parallel_for("halo_pack", Policy(0, count),
                       SlabCopy{a, Kokkos::subview(send_, high), dir, n, gh, e0, e1, true});
  if (direct_) {
    ExecSpace().fence();  // the packs are done before MPI reads the buffer
    comm_.exchange_both(send_.data(), send_.data() + count, recv_.data(), recv_.data() + count, count, lower, upper,
                        dir);
  } else {
    Kokkos::deep_copy(Kokkos::subview(send_host_, both), Kokkos::subview(send_, both));
    comm_.exchange_both(send_host_.data(), send_host_.data() + count, recv_host_.data(), recv_host_.data() + count,
                        count, lower, upper, dir);
    Kokkos::deep_copy(Kokkos::subview(recv_, both), Kokkos::subview(recv_host_, both));
  }
  Kokkos::parallel_for("halo_unpack", Policy(0, count),
                       SlabCopy{a, Kokkos::subview(recv_, low), dir, 0, gh, e0, e1, false});
  Kokkos::parallel_for("halo_unpack", Policy(0, count),
                       SlabCopy{a, Kokkos::subview(recv_, high), dir, n + gh, gh, e0, e1, false});
}

void BlockHalo::exchange(const Array4& a) const {
  // x before y (the y slabs carry the x ghosts just filled: the corners), z last (local).
  if (grid_.gx > 0 && decomposition_.ranks_x > 1) exchange_cut(a, 0);
  if (grid_.gy > 0 && decomposition_.ranks_y > 1) exchange_cut(a, 1);
  local_.exchange(a);
}

}  // namespace granhydro
