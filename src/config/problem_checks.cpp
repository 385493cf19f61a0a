// The [problem] keys (and the shaken layer's single-mode seed, init.mode) against the grid. Only the chosen problem's
// keys are checked: a shaken-layer run keeps the defaults of the others whatever its box (problem.position's default,
// the middle of the default box, may lie outside a small one). Each problem's checks are the function its row of
// config/problem_list.hpp names; check_problem() dispatches on that list.
#include "problem_checks.hpp"

#include <charconv>
#include <string>

#include "granhydro/config/config_error.hpp"

namespace granhydro {
namespace {

// A wavelength needs a few cells for the MUSCL reconstruction to carry it at all.
constexpr int kCellsPerWavelength = 4;

// As to_toml writes a float ("168.0", "1e-06"), so messages read as the resolved config does.
std::string number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

const char* axis_letter(int dir) { return dir == 0 ? "x" : (dir == 1 ? "y" : "z"); }

struct Along {
  int dir;
  int cells;
  double length;
  std::string n_key, L_key;  // "grid.nx", "grid.Lx"
};

Along along(const SimConfig& c, Axis a) {
  const int dir = static_cast<int>(a);
  const GridConfig& g = c.grid;
  const int cells[3] = {g.nx, g.ny, g.nz};
  const double lengths[3] = {g.Lx, g.Ly, g.Lz};
  return Along{dir, cells[dir], lengths[dir], std::string("grid.n") + axis_letter(dir),
               std::string("grid.L") + axis_letter(dir)};
}

// `problem.direction = "x"`, as a message quotes it.
std::string direction_head(const Along& a) { return std::string("problem.direction = \"") + axis_letter(a.dir) + "\""; }

// What a problem's checks see: the config, and where each key got its value.
struct CheckContext {
  const SimConfig& c;
  const KeyLocator& where;

  // Throws a one-line ConfigError placed where `key` was set, else `other`, else problem.name.
  [[noreturn]] void fail(const char* key, const std::string& other, const std::string& message) const {
    std::string at = where(key);
    if (at.empty()) at = where(other.c_str());
    if (at.empty()) at = where("problem.name");
    throw ConfigError(at.empty() ? message : at + ": " + message);
  }
};

// The problem along problem.direction, which needs more than one cell there; `words` name it in the message.
Along checked_direction(const CheckContext& ctx, const std::string& words) {
  const Along a = along(ctx.c, ctx.c.problem.direction);
  if (a.cells < 2)
    ctx.fail("problem.direction", a.n_key,
             direction_head(a) + " has a single cell (" + a.n_key + " = 1): " + words +
                 " needs more than one cell along its direction");
  return a;
}

// The third column of config/problem_list.hpp: one function per problem, or no_grid_checks.

// The single-mode seed of [init] along x, as a wave's modes.
void check_shaken_layer(const CheckContext& ctx) {
  const SimConfig& c = ctx.c;
  const int most = c.grid.nx / kCellsPerWavelength;
  if (c.init.mode > most)
    ctx.fail("init.mode", "grid.nx",
             "init.mode = " + std::to_string(c.init.mode) + " is out of range: a wavelength needs at least " +
                 std::to_string(kCellsPerWavelength) + " cells, so at most " + std::to_string(most) +
                 " for grid.nx = " + std::to_string(c.grid.nx));
}

void check_riemann(const CheckContext& ctx) {
  const ProblemConfig& p = ctx.c.problem;
  const Along a = checked_direction(ctx, "the riemann problem");
  if (!(p.position > 0 && p.position < a.length))
    ctx.fail("problem.position", a.L_key,
             "problem.position = " + number(p.position) + " is out of range: must be a number in (0, " + a.L_key +
                 ") for " + direction_head(a) + "; " + a.L_key + " = " + number(a.length));
}

// sound_wave and shear_wave: a periodic function of x along problem.direction.
void check_wave(const CheckContext& ctx) {
  const ProblemConfig& p = ctx.c.problem;
  const std::string words = std::string("a ") + (p.name == ProblemKind::sound_wave ? "sound_wave" : "shear_wave");
  const Along a = checked_direction(ctx, words);
  // Along z that needs the box to be periodic there too.
  if (a.dir == 2 && !ctx.c.grid.periodic_z)
    ctx.fail("problem.direction", "grid.periodic_z",
             direction_head(a) + " has walls (grid.periodic_z = false): " + words +
                 " needs a periodic direction; set grid.periodic_z = true");
  const int most = a.cells / kCellsPerWavelength;
  if (p.modes > most)
    ctx.fail("problem.modes", a.n_key,
             "problem.modes = " + std::to_string(p.modes) + " is out of range: a wavelength needs at least " +
                 std::to_string(kCellsPerWavelength) + " cells, so at most " + std::to_string(most) + " for " +
                 a.n_key + " = " + std::to_string(a.cells));
}

// uniform: no key of its own depends on the grid.
void no_grid_checks(const CheckContext&) {}

}  // namespace

void check_problem(const SimConfig& c, const KeyLocator& where) {
  const CheckContext ctx{c, where};
  switch (c.problem.name) {
#define GH_PROBLEM_CHECKS(name, set_up, checks) \
  case ProblemKind::name: checks(ctx); return;
    GRANHYDRO_PROBLEMS(GH_PROBLEM_CHECKS)
#undef GH_PROBLEM_CHECKS
  }
}

}  // namespace granhydro
