#pragma once
// The fields a snapshot holds, assembled on the host from the primitive state (outputs only, never
// on the hot path): nu, ux, uy, uz, T, p, Ma (relative to the plate: the container frame is the
// plate's), dpdx and dpdz (centred differences; the wall ghosts are hydrostatic).
#include <string>
#include <vector>

#include "granhydro/io/snapshot.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/physics/granular.hpp"

namespace granhydro {

std::vector<HostField> snapshot_fields(const Fields& f, const Granular& g);

// The names of those fields, in that order (no state needed).
const std::vector<std::string>& snapshot_field_names();

GridShape grid_shape(const Grid& g);

// A rank's block (Grid::block) of the whole grid, as the files written by every rank take it;
// comm: Communicator::fortran_handle() of the writing ranks.
FileBlock file_block(const Grid& block, const Grid& whole, int comm);

}  // namespace granhydro
