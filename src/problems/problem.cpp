// The dispatcher: problem.name picks the set-up, the second column of the problem's row in
// config/problem_list.hpp. A new problem is a file src/problems/<name>.cpp defining its set-up, one
// row in that list and its line in src/CMakeLists.txt (docs/problems.md, "Adding a problem"); the
// driver is not touched.
#include "granhydro/problems/problem.hpp"

namespace granhydro {

void initial_state(const SimConfig& cfg, const Grid& grid, HostView U) {
  switch (cfg.problem.name) {
#define GH_SET_UP(name, set_up, checks) \
  case ProblemKind::name: set_up(cfg, grid, U); return;
    GRANHYDRO_PROBLEMS(GH_SET_UP)
#undef GH_SET_UP
  }
}

}  // namespace granhydro
