#pragma once
// Ghost exchange across periodic directions. Every periodic ghost fill goes through this one
// interface, so an MPI domain decomposition can replace it (exchanging with neighbour ranks)
// without touching any kernel.
#include "granhydro/mesh/fields.hpp"

namespace granhydro {

class HaloExchange {
 public:
  virtual ~HaloExchange() = default;
  // Fill the ghost cells of every variable of `a` in the periodic directions.
  virtual void exchange(const Array4& a) const = 0;
  // The same in two halves, for work done while messages travel (boundary/block_halo.hpp):
  // begin() fills what it can and returns whether anything is left for finish(); until finish(a)
  // the ghosts of a direction with late(dir) may be stale, and so may every ghost of the columns
  // and rows in them. Work between the two reads only what mesh/halo_split.hpp calls inner.
  virtual bool begin(const Array4& a) const {
    exchange(a);
    return false;
  }
  virtual void finish(const Array4&) const {}
  virtual bool late(int) const { return false; }
};

// Single-domain periodic wrap in x and y, and in z when the box has no walls. A decomposed run's
// BlockHalo (boundary/block_halo.hpp) uses it for the directions its blocks do not cut.
class PeriodicHalo final : public HaloExchange {
 public:
  PeriodicHalo(const Grid& g, bool periodic_z, bool wrap_x = true, bool wrap_y = true)
      : grid_(g), wrap_{wrap_x, wrap_y, periodic_z} {}
  void exchange(const Array4& a) const override;
  // The same for the ghosts of some columns only (i, j in `columns`, every k; k0, nk unused):
  // each wrap writes the ghosts whose other two coordinates lie in them (mesh/halo_split.hpp).
  void wrap_columns(const Array4& a, const Box& columns) const;

 private:
  Grid grid_;
  bool wrap_[3];  // which directions wrap here
};

}  // namespace granhydro
