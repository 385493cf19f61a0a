#pragma once
// The problems, listed once (docs/problems.md, "Adding a problem"): one row X(name, set-up, checks) per
// problem, in the order messages and docs/config.md show them. Every use of a problem is an expansion of
// this list, each by the layer allowed to see its column:
// - config/ (host code, below the kernels): the enum ProblemKind (config/run_config.hpp), the spelling of
//   problem.name (#name, src/config/key_table.cpp) and the checks against the grid (src/config/validate.cpp,
//   which defines the third column; no_grid_checks where a problem has none);
// - problems/ (kernel code): the set-up's declaration (problems/problem.hpp) and initial_state()'s dispatch
//   (src/problems/problem.cpp); the second column is defined in src/problems/<name>.cpp.
// Why a macro and not a table of function pointers: no one C++ table can hold both functions. The set-ups are
// kernel code (Kokkos host views), which config/ may not link; the checks run when a config is read, before any
// kernel and without one (`granhydro check`, config_tests link granhydro_config alone). A list of names that
// each layer expands keeps that order of the libraries and still names each problem once. Every switch over
// ProblemKind that is generated from it is complete by construction; -Werror=switch still catches one written
// by hand.
#define GRANHYDRO_PROBLEMS(X)                           \
  X(shaken_layer, set_shaken_layer, check_shaken_layer) \
  X(riemann, set_riemann, check_riemann)                \
  X(uniform, set_uniform, no_grid_checks)               \
  X(sound_wave, set_sound_wave, check_wave)             \
  X(shear_wave, set_shear_wave, check_wave)
