#pragma once
// The ghost cells of the primitive state W, filled for the next kernel: the periodic images (one
// domain) or the neighbours' edge cells (a decomposed run's BlockHalo), and the plate and ceiling
// mirror, in the order that lets a decomposed run's messages travel while the faces that do not
// wait for them are computed. The driver only says when: begin() before the fluxes, finish()
// where they need the late ghosts (AthenaK's bvals/ and Idefix's SetBoundaries() own the same).
//
// One domain: every ghost in one launch (boundary/box_ghosts.hpp), nothing in flight. Several:
// begin() posts the messages and mirrors the walls of the columns that are not waiting for them
// (mesh/halo_split.hpp: columns_on_time); finish() lands the messages, then mirrors the walls of
// the columns they brought, with the gravity begin() was given, so each ghost is written once a
// fill, after the cells it mirrors.
#include <memory>

#include "granhydro/boundary/halo.hpp"
#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/parallel/communicator.hpp"
#include "granhydro/parallel/decomposition.hpp"

namespace granhydro {

// The interior faces of one direction as boxes: `early` reads no ghost still in flight (the whole
// face box when nothing is), `late` the rest (mesh/halo_split.hpp); together they cover every face
// once.
struct FaceBoxes {
  Box early;
  Box late[4];
  int lates = 0;
};

class GhostCells {
 public:
  // block: this rank's grid (the whole grid on one domain).
  GhostCells(const Grid& block, const Decomposition& d, const Communicator& comm, bool periodic_z,
             const WallConfig& walls);

  // Every ghost of W now; g_eff: the effective gravity at the time W is for (the wall ghosts'
  // pressure is hydrostatic).
  void fill(const Array4& W, double g_eff) {  // every variable
    begin(W, g_eff);
    finish(W);
  }
  // A fill in two halves: until finish() the ghosts of the late directions (and the wall ghosts of
  // their columns) may be stale. One fill at a time: begin() first lands one still in flight.
  // vars: the variables filled (the others' ghosts keep what they hold); finish() takes the W
  // begin() was given.
  void begin(const Array4& W, double g_eff, PrimRange vars = {});
  void finish(const Array4& W);
  bool in_flight() const { return in_flight_; }
  // Direction d's interior faces split around the ghosts in flight now.
  FaceBoxes face_boxes(int d) const;
  // The interior cells split the same way (`early`: those that read no ghost in flight), for a kernel
  // whose cells read no cell further than the ghost width away (the fused parabolic stage).
  FaceBoxes cell_boxes() const;
  // The exchange itself, for the positivity fallback's refill of the cells it repairs.
  const HaloExchange& halo() const { return *halo_; }

 private:
  Grid grid_;
  bool one_domain_, periodic_z_;
  WallConfig walls_;
  std::unique_ptr<HaloExchange> halo_;
  bool in_flight_ = false;
  double g_eff_ = 0;               // the gravity of the fill in flight (its late wall ghosts)
  PrimRange vars_;                 // and its variables,
  Array4 in_flight_vars_;          // as the view of W its messages land in
  bool late_[2] = {false, false};  // the directions whose ghosts are in flight (x, y)

  FaceBoxes split(const Box& box) const;  // a box of faces or cells around the ghosts in flight
};

}  // namespace granhydro
