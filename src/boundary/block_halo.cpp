#include "granhydro/boundary/block_halo.hpp"

#include <cstdlib>
#include <cstring>

#include "granhydro/mesh/halo_split.hpp"
#include "granhydro/mesh/loops.hpp"

namespace granhydro {
namespace {

// Copy between the ghost-width slab of direction dir starting at array index `first` and a flat
// buffer (pack: slab -> buffer; unpack: buffer -> slab), over every z and the rows [o1_first,
// o1_first + e1) of the other horizontal direction. Buffer order: var, z, row, position in the
// slab (fastest).
struct SlabCopy {
  Array4 a;
  Kokkos::View<double*, ExecSpace::memory_space> buf;
  int dir, first, gh;
  int e0, e1;    // z extent, rows
  int o1_first;  // the first row
  bool pack;

  // variable, z, row, position in the slab; the buffer's slot follows from them
  KOKKOS_INLINE_FUNCTION void operator()(const int v, const int o0, const int row, const int g) const {
    const long idx = ((long(v) * e0 + o0) * e1 + row) * gh + g;
    const int o1 = o1_first + row;
    const int c = first + g;
    double& cell = dir == 0 ? a(v, o0, o1, c) : a(v, o0, c, o1);
    if (pack)
      buf(idx) = cell;
    else
      cell = buf(idx);
  }
};

// GRANHYDRO_HALO_OVERLAP=0 turns the overlap off; anything else (or nothing) leaves it on.
bool overlap_from_environment() {
  const char* v = std::getenv("GRANHYDRO_HALO_OVERLAP");
  return !(v && std::strcmp(v, "0") == 0);
}

}  // namespace

BlockHalo::BlockHalo(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z)
    : grid_(block),
      decomposition_(d),
      comm_(comm),
      local_(block, periodic_z, d.ranks_x == 1, d.ranks_y == 1),
      direct_(kHostMemory || Communicator::accepts_device_memory()),
      overlap_(overlap_from_environment()) {}

bool BlockHalo::cut(int dir) const {
  return dir == 0 ? grid_.gx > 0 && decomposition_.ranks_x > 1 : grid_.gy > 0 && decomposition_.ranks_y > 1;
}

void BlockHalo::post(const Array4& a, Messages& m, int dir, int o1_first, int o1_count, int tag) const {
  const int nvar = int(a.extent(0));
  const int n = dir == 0 ? grid_.nx : grid_.ny, gh = dir == 0 ? grid_.gx : grid_.gy;
  const int e0 = grid_.NZ();
  const long count = long(nvar) * e0 * o1_count * gh;  // one slab
  if (long(m.send.extent(0)) < 2 * count) {
    m.send = Buffer("halo_send", 2 * count);
    m.recv = Buffer("halo_recv", 2 * count);
    if (!direct_) {
      m.send_host = Kokkos::create_mirror_view(m.send);
      m.recv_host = Kokkos::create_mirror_view(m.recv);
    }
  }
  m.dir = dir;
  m.o1_first = o1_first;
  m.o1_count = o1_count;
  m.count = count;
  const Decomposition& d = decomposition_;
  const int lower = dir == 0 ? d.rank_at(d.cx() - 1, d.cy()) : d.rank_at(d.cx(), d.cy() - 1);
  const int upper = dir == 0 ? d.rank_at(d.cx() + 1, d.cy()) : d.rank_at(d.cx(), d.cy() + 1);
  using Range = std::pair<long, long>;
  const Range low(0L, count), high(count, 2 * count), both(0L, 2 * count);
  // Buffer halves: [0, count) the lower side's slab, [count, 2 count) the upper side's. The packs
  // and unpacks index the message buffer, not a box of cells (mesh/loops.hpp): one buffer slot per
  // variable and ghost cell, in the order the neighbour unpacks them.
  // Sent: the lowest interior slab [gh, 2 gh) down, the highest [n, n + gh) up.
  const IndexPolicy<4> slab({0, 0, 0, 0}, {nvar, e0, o1_count, gh});
  Kokkos::parallel_for("halo_pack", slab,
                       SlabCopy{a, Kokkos::subview(m.send, low), dir, gh, gh, e0, o1_count, o1_first, true});
  Kokkos::parallel_for("halo_pack", slab,
                       SlabCopy{a, Kokkos::subview(m.send, high), dir, n, gh, e0, o1_count, o1_first, true});
  if (direct_) {
    ExecSpace().fence();  // the packs are done before MPI reads the buffer
    m.pending = comm_.post_both(m.send.data(), m.send.data() + count, m.recv.data(), m.recv.data() + count, count,
                                lower, upper, tag);
  } else {
    Kokkos::deep_copy(Kokkos::subview(m.send_host, both), Kokkos::subview(m.send, both));
    m.pending = comm_.post_both(m.send_host.data(), m.send_host.data() + count, m.recv_host.data(),
                                m.recv_host.data() + count, count, lower, upper, tag);
  }
}

void BlockHalo::complete(const Array4& a, Messages& m) const {
  const int dir = m.dir;
  const long count = m.count;
  const int n = dir == 0 ? grid_.nx : grid_.ny, gh = dir == 0 ? grid_.gx : grid_.gy;
  const int e0 = grid_.NZ();
  using Range = std::pair<long, long>;
  const Range low(0L, count), high(count, 2 * count), both(0L, 2 * count);
  comm_.wait(m.pending);
  if (!direct_) Kokkos::deep_copy(Kokkos::subview(m.recv, both), Kokkos::subview(m.recv_host, both));
  // Received: the lower block's highest slab into the ghosts [0, gh), the upper block's lowest
  // into [n + gh, n + 2 gh).
  const IndexPolicy<4> slab({0, 0, 0, 0}, {int(a.extent(0)), e0, m.o1_count, gh});
  Kokkos::parallel_for("halo_unpack", slab,
                       SlabCopy{a, Kokkos::subview(m.recv, low), dir, 0, gh, e0, m.o1_count, m.o1_first, false});
  Kokkos::parallel_for("halo_unpack", slab,
                       SlabCopy{a, Kokkos::subview(m.recv, high), dir, n + gh, gh, e0, m.o1_count, m.o1_first, false});
}

void BlockHalo::exchange_cut(const Array4& a, int dir) const {
  post(a, messages_[dir], dir, 0, dir == 0 ? grid_.NY() : grid_.NX(), dir);
  complete(a, messages_[dir]);
}

void BlockHalo::exchange_corners(const Array4& a) const {
  const int gy = grid_.gy, ny = grid_.ny;
  post(a, messages_[2], 0, 0, gy, 2);
  post(a, messages_[3], 0, ny + gy, gy, 3);
  complete(a, messages_[2]);
  complete(a, messages_[3]);
}

void BlockHalo::exchange(const Array4& a) const {
  // x before y (the y slabs carry the x ghosts just filled: the corners), z last (local).
  if (cut(0)) exchange_cut(a, 0);
  if (cut(1)) exchange_cut(a, 1);
  local_.exchange(a);
}

bool BlockHalo::begin(const Array4& a) const {
  if (!overlap_ || !(cut(0) || cut(1))) {
    exchange(a);
    return false;
  }
  const bool both = cut(0) && cut(1);
  // Every slab reads interior cells only, before any ghost below is written.
  if (cut(0)) post(a, messages_[0], 0, both ? grid_.gy : 0, both ? grid_.ny : grid_.NY(), 0);
  if (cut(1)) post(a, messages_[1], 1, both ? grid_.gx : 0, both ? grid_.nx : grid_.NX(), 1);
  local_.wrap_columns(a, columns_on_time(grid_, cut(0), cut(1)));
  pending_ = true;
  return true;
}

void BlockHalo::finish(const Array4& a) const {
  if (!pending_) return;
  if (cut(0)) complete(a, messages_[0]);
  if (cut(1)) complete(a, messages_[1]);
  if (cut(0) && cut(1)) exchange_corners(a);  // reads the y ghosts just unpacked
  Box late_columns[4];
  const int n = columns_late(grid_, cut(0), cut(1), late_columns);
  for (int q = 0; q < n; ++q) local_.wrap_columns(a, late_columns[q]);
  pending_ = false;
}

}  // namespace granhydro
