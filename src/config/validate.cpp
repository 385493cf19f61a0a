// Validation in one place (validate.hpp), and the public validate().
#include "validate.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>

#include "assign.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/config/sweep_plan.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

// Whether x satisfies a numeric bound (bounds on other keys are resolved by the caller).
bool satisfies(const Bound& b, bool lower, double x, double bound) {
  switch (b.kind) {
    case Bound::none: return true;
    case Bound::open: return lower ? x > bound : x < bound;
    case Bound::closed: return lower ? x >= bound : x <= bound;
  }
  return true;
}

// x against the numeric ends of d's range (not the ends set by other keys).
bool in_numeric_range(const KeyDef& d, double x) {
  return (d.lo.other || satisfies(d.lo, true, x, d.lo.value)) && (d.hi.other || satisfies(d.hi, false, x, d.hi.value));
}

const SetAt* setting_of(const KeyDef& d, const SetMap* set) {
  if (!set) return nullptr;
  const auto it = set->find(&d);
  return it == set->end() ? nullptr : &it->second;
}

// A key's value for a message: as written where it was set, else as to_toml writes it.
std::string shown(const KeyDef& d, const SimConfig& c, const SetMap* set) {
  const SetAt* s = setting_of(d, set);
  return s ? s->raw : format_value(d, c);
}

// The checks of one key that need no other key. The reader did them already for what it read;
// validate() needs them for configs built in code.
void check_own(const KeyDef& d, const SimConfig& c, const std::string& head, const std::string& where) {
  std::visit(Overloaded{[&](std::uint64_t* p) {
                          if (*p > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
                            fail(where, head + " is out of range: " + must_be(d) + " (and a 64-bit signed integer)");
                        },
                        [&](std::string* p) {
                          if (p->empty()) fail(where, head + ": " + must_be(d));
                        },
                        [&](const ChoiceRef& r) {
                          const int v = r.get(r.target);
                          for (const Choice& ch : *r.choices)
                            if (ch.value == v) return;
                          fail(where, full_name(d) + " holds an invalid enum value (" + std::to_string(v) +
                                          "): " + must_be(d));
                        },
                        [](bool*) {}, [&](auto*) { check_range(d, number_of(d, c), head, where); }},
             field_of(d, c));
}

// One end of d's range that is another key's value, e.g. nu_cap < nu_max. The message is placed
// at whichever of the two keys was set last: that setting made the pair inconsistent.
void check_against_other(const KeyDef& d, const Bound& b, bool lower, const SimConfig& c, const SetMap* set) {
  const KeyDef* other = find_key(b.other);
  if (satisfies(b, lower, number_of(d, c), number_of(*other, c))) return;
  const SetAt* mine = setting_of(d, set);
  const SetAt* theirs = setting_of(*other, set);
  const SetAt* blamed = (theirs && (!mine || theirs->order > mine->order)) ? theirs : mine;
  // Where the other key's value came from, unless the message is already placed there.
  std::string mine_note, their_note;
  if (set) {
    mine_note = mine ? "" : " (default)";
    their_note = theirs ? (theirs == blamed ? "" : " (" + theirs->where + ")") : " (default)";
  }
  fail(blamed ? blamed->where : "", full_name(d) + " = " + shown(d, c, set) + mine_note + " is out of range: " +
                                        must_be(d) + "; " + b.other + " = " + shown(*other, c, set) + their_note);
}

// The run must end: after run.cycles of a driven plate, at run.t_end, or after run.max_steps.
// The plate is driven when gravity, frequency and amplitude are all on (boundary/plate.hpp's
// Plate::driven(), written out here so that config/ needs nothing above it). The message is
// placed at the last setting of the keys involved (the defaults alone always have an end).
void check_has_an_end(const SimConfig& c, const SetMap* set) {
  const bool driven = c.drive.g > 0 && c.drive.fstar > 0 && c.drive.Gamma > 0;
  const bool has_end_time = c.run.t_end > 0;
  std::string where;
  int latest = 0;
  for (const char* name : {"run.cycles", "run.t_end", "run.max_steps", "drive.g", "drive.fstar", "drive.Gamma"}) {
    const SetAt* s = setting_of(*find_key(name), set);
    if (s && s->order > latest) {
      latest = s->order;
      where = s->where;
    }
  }
  if (!has_end_time && !(driven && c.run.cycles > 0) && c.run.max_steps <= 0)
    fail(where,
         "nothing to run: set run.cycles > 0 (with drive.Gamma > 0 and drive.g > 0), run.t_end > 0 or "
         "run.max_steps > 0");
  if (!has_end_time && !driven && c.run.max_steps > 0)
    fail(where, "run.max_steps alone needs an end time: set run.t_end > 0 (the plate is not driven)");
}

// ---- the [problem] keys against the grid ----
// The [problem] keys (and the shaken layer's single-mode seed, init.mode) against the grid, which no
// single key's range can say. Only the chosen problem's keys are checked: a shaken-layer run keeps the
// defaults of the others whatever its box (problem.position's default, the middle of the default box,
// may lie outside a small one). Each problem's checks are the function its row of
// config/problem_list.hpp names; check_problem() dispatches on that list.

// Where a key got its value ("run.toml:12", "--set grid.nx=64"), or "" where it kept its default.
using KeyLocator = std::function<std::string(const char* key)>;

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
  [[noreturn]] void refuse(const char* key, const std::string& other, const std::string& message) const {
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
    ctx.refuse("problem.direction", a.n_key,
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
    ctx.refuse("init.mode", "grid.nx",
               "init.mode = " + std::to_string(c.init.mode) + " is out of range: a wavelength needs at least " +
                   std::to_string(kCellsPerWavelength) + " cells, so at most " + std::to_string(most) +
                   " for grid.nx = " + std::to_string(c.grid.nx));
}

void check_riemann(const CheckContext& ctx) {
  const ProblemConfig& p = ctx.c.problem;
  const Along a = checked_direction(ctx, "the riemann problem");
  if (!(p.position > 0 && p.position < a.length))
    ctx.refuse("problem.position", a.L_key,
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
    ctx.refuse("problem.direction", "grid.periodic_z",
               direction_head(a) + " has walls (grid.periodic_z = false): " + words +
                   " needs a periodic direction; set grid.periodic_z = true");
  const int most = a.cells / kCellsPerWavelength;
  if (p.modes > most)
    ctx.refuse("problem.modes", a.n_key,
               "problem.modes = " + std::to_string(p.modes) + " is out of range: a wavelength needs at least " +
                   std::to_string(kCellsPerWavelength) + " cells, so at most " + std::to_string(most) + " for " +
                   a.n_key + " = " + std::to_string(a.cells));
}

// uniform: no key of its own depends on the grid.
void no_grid_checks(const CheckContext&) {}

// Throws a one-line ConfigError that names the [problem] key and the key it conflicts with,
// placed where the [problem] key was set (else the other key, else problem.name).
void check_problem(const SimConfig& c, const KeyLocator& where) {
  const CheckContext ctx{c, where};
  switch (c.problem.name) {
#define GH_PROBLEM_CHECKS(name, set_up, checks) \
  case ProblemKind::name: checks(ctx); return;
    GRANHYDRO_PROBLEMS(GH_PROBLEM_CHECKS)
#undef GH_PROBLEM_CHECKS
  }
}

}  // namespace

void check_range(const KeyDef& d, double x, const std::string& head, const std::string& where) {
  if (!std::isfinite(x)) fail(where, head + " is out of range: " + must_be(d, true));
  if (!in_numeric_range(d, x)) fail(where, head + " is out of range: " + must_be(d));
}

void check_config(const SimConfig& c, const SetMap* set) {
  for (const KeyDef& d : key_table()) {
    const SetAt* s = setting_of(d, set);
    check_own(d, c, full_name(d) + " = " + shown(d, c, set), s ? s->where : "");
  }
  for (const KeyDef& d : key_table()) {
    if (d.lo.other) check_against_other(d, d.lo, true, c, set);
    if (d.hi.other) check_against_other(d, d.hi, false, c, set);
  }
  check_has_an_end(c, set);
  check_problem(c, [set](const char* key) {
    const KeyDef* d = find_key(key);
    const SetAt* s = d ? setting_of(*d, set) : nullptr;
    return s ? s->where : std::string();
  });
  // [sweep]'s list (only `granhydro sweep` runs it, but a broken file is refused by every command),
  // placed at the key its message starts with.
  try {
    sweep_points(c.sweep);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    const KeyDef* d = find_key(msg.substr(0, msg.find(' ')));
    const SetAt* s = d ? setting_of(*d, set) : nullptr;
    fail(s ? s->where : "", msg);
  }
}

void check_restart_overrides(const std::vector<std::string>& overrides, const std::string& checkpoint) {
  for (const std::string& o : overrides) {
    const std::optional<std::string_view> name = override_name(o);
    if (!name) continue;
    const auto dot = name->find('.');
    const std::string_view section = name->substr(0, dot);
    if (dot == std::string_view::npos || section == "run" || section == "output") continue;
    // Which kernels take the RKL2 stages changes no number (numerics/super_time_step.hpp): a
    // checkpoint may continue with the other set, on a GPU or a CPU alike.
    if (*name == "numerics.rkl2_kernel") continue;
    const std::string key(*name);
    throw ConfigError("--set " + o + ": " + key + " cannot change on a restart: a restart continues " + checkpoint +
                      " with the checkpoint's own physics, grid and numerics (only run.* and output.* keys, and "
                      "numerics.rkl2_kernel, may change); start a new run from its config.toml to change " +
                      key);
  }
}

void check_restart_grid(const SimConfig& c, int nx, int ny, int nz) {
  const GridConfig& g = c.grid;
  if (g.nx != nx || g.ny != ny || g.nz != nz)
    throw ConfigError("the grid of the configuration differs from the checkpoint's; --set cannot change grid.*");
}

}  // namespace granhydro::config

namespace granhydro {

void validate(const SimConfig& c) { config::check_config(c, nullptr); }

}  // namespace granhydro
