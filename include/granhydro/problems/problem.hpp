#pragma once
// Problem set-ups, as AthenaK's problem generators: the initial state of a run, chosen by
// problem.name (docs/problems.md). One file per problem in src/problems/, one row per problem in
// config/problem_list.hpp; the driver sees only initial_state(), which dispatches. Each writes the
// interior cells of the conserved host array; the ghosts are the boundaries' business, filled once
// the state is on the device.
#include <Kokkos_Core.hpp>

#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/grid.hpp"

namespace granhydro {

// The conserved state on the host, ghosts included, laid out as Fields::U: (var, k, j, i).
using HostView = Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace>;

// The configured problem's initial state.
void initial_state(const SimConfig& cfg, const Grid& grid, HostView U);

// The problems' set-ups, one per row of config/problem_list.hpp, each defined in src/problems/<name>.cpp (whose
// opening comment says what state it sets).
#define GRANHYDRO_SET_UP_DECLARATION(name, set_up, checks) \
  void set_up(const SimConfig& cfg, const Grid& grid, HostView U);
GRANHYDRO_PROBLEMS(GRANHYDRO_SET_UP_DECLARATION)
#undef GRANHYDRO_SET_UP_DECLARATION

}  // namespace granhydro
