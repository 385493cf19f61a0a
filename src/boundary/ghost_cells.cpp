#include "granhydro/boundary/ghost_cells.hpp"

#include "granhydro/boundary/block_halo.hpp"
#include "granhydro/boundary/box_ghosts.hpp"
#include "granhydro/boundary/walls.hpp"
#include "granhydro/mesh/halo_split.hpp"

namespace granhydro {

namespace {
std::unique_ptr<HaloExchange> halo_of(const Grid& block, const Decomposition& d, const Communicator& comm,
                                      bool periodic_z) {
  if (d.size() == 1) return std::make_unique<PeriodicHalo>(block, periodic_z);
  return std::make_unique<BlockHalo>(block, d, comm, periodic_z);
}
}  // namespace

GhostCells::GhostCells(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z,
                       const WallConfig& walls)
    : grid_(block),
      one_domain_(d.size() == 1),
      periodic_z_(periodic_z),
      walls_(walls),
      halo_(halo_of(block, d, comm, periodic_z)) {}

void GhostCells::begin(const Array4& W, double g_eff, PrimRange vars) {
  finish(W);
  if (one_domain_) {
    // Every ghost in one launch, straight from the cells it stands for.
    fill_box_ghosts(W, grid_, periodic_z_, walls_, g_eff, vars);
    return;
  }
  // The messages carry the range's variables only: the exchange copies every variable of the
  // array it is given, here a view of the range (LayoutRight: each variable a contiguous block).
  vars_ = vars;
  in_flight_vars_ =
      vars.from == 0 && vars.to == kNPrim
          ? W
          : Array4(Kokkos::subview(W, Kokkos::make_pair(vars.from, vars.to), Kokkos::ALL, Kokkos::ALL, Kokkos::ALL));
  in_flight_ = halo_->begin(in_flight_vars_);
  g_eff_ = g_eff;
  late_[0] = halo_->late(0);
  late_[1] = halo_->late(1);
  // The walls mirror each column's own cells: those of the columns that are not late now.
  if (!periodic_z_) fill_wall_ghosts(W, grid_, walls_, g_eff, columns_on_time(grid_, late_[0], late_[1]), vars);
}

void GhostCells::finish(const Array4& W) {
  if (!in_flight_) return;
  halo_->finish(in_flight_vars_);
  in_flight_vars_ = Array4();
  in_flight_ = false;
  if (periodic_z_) return;
  Box late_columns[4];  // those that landed: their wall ghosts are the neighbour's, before its walls
  const int n = columns_late(grid_, late_[0], late_[1], late_columns);
  for (int q = 0; q < n; ++q) fill_wall_ghosts(W, grid_, walls_, g_eff_, late_columns[q], vars_);
}

FaceBoxes GhostCells::face_boxes(int d) const { return split(grid_.faces(d)); }

FaceBoxes GhostCells::cell_boxes() const { return split(grid_.interior()); }

FaceBoxes GhostCells::split(const Box& box) const {
  FaceBoxes b;
  if (!in_flight_) {
    b.early = box;
    return b;
  }
  const HaloSplit s = split_by_halo(box, grid_, late_[0], late_[1]);
  b.early = s.inner;
  b.lates = s.rims;
  for (int r = 0; r < s.rims; ++r) b.late[r] = s.rim[r];
  return b;
}

}  // namespace granhydro
