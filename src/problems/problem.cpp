// The dispatcher: problem.name picks the set-up. A new problem is a file in src/problems/, a
// declaration in problems/problem.hpp, a ProblemKind, its spelling in config/key_table.cpp and
// a case here; the driver is not touched.
#include "granhydro/problems/problem.hpp"

namespace granhydro {

void initial_state(const SimConfig& cfg, const Grid& grid, HostView U) {
  switch (cfg.problem.name) {
    case ProblemKind::shaken_layer: set_shaken_layer(cfg, grid, U); return;
    case ProblemKind::riemann: set_riemann(cfg, grid, U); return;
    case ProblemKind::uniform: set_uniform(cfg, grid, U); return;
    case ProblemKind::sound_wave: set_sound_wave(cfg, grid, U); return;
    case ProblemKind::shear_wave: set_shear_wave(cfg, grid, U); return;
  }
}

}  // namespace granhydro
