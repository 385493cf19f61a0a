#pragma once
// Problem set-ups, as AthenaK's problem generators: the initial state of a run, chosen by
// problem.name (docs/problems.md). One file per problem in src/problems/; the driver sees only
// initial_state(), which dispatches. Each writes the interior cells of the conserved host array;
// the ghosts are the boundaries' business, filled once the state is on the device.
#include <Kokkos_Core.hpp>

#include "granhydro/config/run_config.hpp"
#include "granhydro/mesh/grid.hpp"

namespace granhydro {

// The conserved state on the host, ghosts included, laid out as Fields::U: (var, k, j, i).
using HostView = Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace>;

// The configured problem's initial state.
void initial_state(const SimConfig& cfg, const Grid& grid, HostView U);

// The problems (src/problems/<name>.cpp).
// [init]'s elastic hydrostatic layer (brief §9.3) or uniform gas at rest, with the seeded perturbation.
void set_shaken_layer(const SimConfig& cfg, const Grid& grid, HostView U);
// Two uniform states either side of a plane normal to problem.direction at problem.position.
void set_riemann(const SimConfig& cfg, const Grid& grid, HostView U);
// problem.state everywhere, n perturbed as the shaken layer's when init.perturbation > 0.
void set_uniform(const SimConfig& cfg, const Grid& grid, HostView U);
// A travelling adiabatic sound wave on problem.state: the linear eigenmode of the Goldshtein EOS.
void set_sound_wave(const SimConfig& cfg, const Grid& grid, HostView U);
// A transverse velocity wave on problem.state (brief §9.2): n, T and p uniform.
void set_shear_wave(const SimConfig& cfg, const Grid& grid, HostView U);

}  // namespace granhydro
