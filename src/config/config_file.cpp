// TOML run configs (see include/granhydro/config/config_file.hpp and docs/config.md).
//
// The file has four parts:
//   1. the key table: one row per SimConfig member (section, key, bounds, units, meaning, accessor);
//   2. a strict reader for the TOML subset we accept (sections, key = scalar, comments);
//   3. assignment with type and range checks, `--set` overrides, and the checks across keys;
//   4. the printers: to_toml and the Markdown reference.
// Everything that knows about a particular key lives in part 1, so adding a SimConfig member means
// adding one row there (and to the hand-written member list of tests/config/test_config_file.cpp,
// whose round-trip test then fails until the row exists).
#include "granhydro/config/config_file.hpp"
#include "problem_checks.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace granhydro {
namespace {

// ============================================================================================
// 1. The key table
// ============================================================================================

// An enum member seen through its integer value, so that one code path serves every choice key.
struct Choice {
  const char* name;
  int value;
};
using Choices = std::vector<Choice>;

struct ChoiceRef {
  void* target;
  const Choices* choices;
  int (*get)(const void*);
  void (*set)(void*, int);
};

// The SimConfig member behind a key. The alternative held fixes the key's TOML type.
using FieldRef = std::variant<int*, long*, std::uint64_t*, double*, bool*, std::string*, ChoiceRef>;
using FieldFn = FieldRef (*)(SimConfig&);

// The spelling of every enum value; the order is the order shown in messages and docs.
const Choices& choices_for(Integrator) {
  static const Choices c{{"euler", int(Integrator::euler)}, {"rk2", int(Integrator::rk2)}};
  return c;
}
const Choices& choices_for(Parabolic) {
  static const Choices c{{"explicit", int(Parabolic::explicit_stages)}, {"rkl2", int(Parabolic::rkl2)}};
  return c;
}
const Choices& choices_for(Limiter) {
  static const Choices c{{"minmod", int(Limiter::minmod)}, {"mc", int(Limiter::mc)}};
  return c;
}
const Choices& choices_for(Riemann) {
  static const Choices c{{"hll", int(Riemann::hll)}, {"rusanov", int(Riemann::rusanov)}};
  return c;
}
const Choices& choices_for(WallSlip) {
  static const Choices c{{"no_slip", int(WallSlip::no_slip)}, {"free_slip", int(WallSlip::free_slip)}};
  return c;
}
const Choices& choices_for(WallThermal) {
  static const Choices c{{"adiabatic", int(WallThermal::adiabatic)},
                         {"inelastic", int(WallThermal::inelastic)}};
  return c;
}
const Choices& choices_for(InitProfile) {
  static const Choices c{{"hydrostatic", int(InitProfile::hydrostatic)},
                         {"uniform", int(InitProfile::uniform)}};
  return c;
}
const Choices& choices_for(ProblemKind) {
  static const Choices c{{"shaken_layer", int(ProblemKind::shaken_layer)}, {"riemann", int(ProblemKind::riemann)},
                         {"uniform", int(ProblemKind::uniform)}, {"sound_wave", int(ProblemKind::sound_wave)},
                         {"shear_wave", int(ProblemKind::shear_wave)}};
  return c;
}
const Choices& choices_for(Axis) {
  static const Choices c{{"x", int(Axis::x)}, {"y", int(Axis::y)}, {"z", int(Axis::z)}};
  return c;
}

FieldRef to_ref(int& x) { return &x; }
FieldRef to_ref(long& x) { return &x; }
FieldRef to_ref(std::uint64_t& x) { return &x; }
FieldRef to_ref(double& x) { return &x; }
FieldRef to_ref(bool& x) { return &x; }
FieldRef to_ref(std::string& x) { return &x; }
template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
FieldRef to_ref(E& e) {
  return ChoiceRef{&e, &choices_for(E{}),
                   [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
                   [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }};
}

// One end of an allowed interval: none, open (strict) or closed, at a number or at another key's
// value (`other`, a full key name). Bounds on other keys can only be checked once the whole config
// is known, so they are checked in validate(), not while a line is read.
struct Bound {
  enum Kind { none, open, closed };
  Kind kind = none;
  double value = 0.0;
  const char* other = nullptr;
};
constexpr Bound any() { return {}; }
constexpr Bound gt(double v) { return {Bound::open, v, nullptr}; }
constexpr Bound ge(double v) { return {Bound::closed, v, nullptr}; }
constexpr Bound lt(double v) { return {Bound::open, v, nullptr}; }
constexpr Bound le(double v) { return {Bound::closed, v, nullptr}; }
constexpr Bound gt_key(const char* k) { return {Bound::open, 0.0, k}; }
constexpr Bound lt_key(const char* k) { return {Bound::open, 0.0, k}; }

struct KeyDef {
  const char* section;
  const char* key;
  Bound lo, hi;         // numbers only; string keys must be non-empty, choices one of the names
  const char* units;    // "-" for dimensionless
  const char* meaning;  // one line for docs/config.md
  FieldFn field;        // the member: SimConfig::<section>.<key>
};

struct SectionDef {
  const char* name;
  const char* meaning;
};

// The accessor of a member; a macro because a captureless lambda per row is the whole point.
#define GH_FIELD(member) [](SimConfig& c) { return to_ref(c.member); }

const std::vector<SectionDef>& sections() {
  static const std::vector<SectionDef> s{
      {"grid", "The box and its cells. z is vertical: the plate is at z = 0, the ceiling at z = Lz."},
      {"granular",
       "The constitutive model of Bougie & Duckert (2011): Jenkins-Richman transport for "
       "inelastic hard spheres with the Goldshtein equation of state."},
      {"drive", "The vibrating plate and gravity."},
      {"walls", "Boundary conditions at the plate and the ceiling."},
      {"floors", "Positivity floors on the volume fraction and the temperature."},
      {"numerics", "Time integration, reconstruction, fluxes and time-step control."},
      {"init", "The initial state."},
      {"problem",
       "The problem set-up (docs/problems.md): the shaken layer of [init], or a verification state of "
       "brief 9. Each problem reads only its own keys. Checked against the grid after all overrides, "
       "for the chosen problem only: direction must have more than one cell, position must lie inside "
       "the box, a wave needs a periodic direction (along z: grid.periodic_z) and at least 4 cells per "
       "wavelength."},
      {"run", "When the run stops."},
      {"output", "Snapshots, history, checkpoints and progress reports."},
  };
  return s;
}

// Ranges (documented in docs/config.md, which is generated from this table):
// sizes are capped at 1e5 cells per direction so that nx*ny*nz cannot overflow an int index
// silently in a typo like nx = 1000000; volume fractions are strictly inside (0, 1); safety
// factors are in (0, 1]; everything counted in steps or cycles is >= 0 with 0 meaning "off".
const std::vector<KeyDef>& key_table() {
  static const std::vector<KeyDef> t{
      // [grid]
      {"grid", "nx", ge(1), le(100000), "cells", "interior cells along x", GH_FIELD(grid.nx)},
      {"grid", "ny", ge(1), le(100000), "cells",
       "interior cells along y; 1 is quasi-2D (nx = ny = 1: a column)", GH_FIELD(grid.ny)},
      {"grid", "nz", ge(1), le(100000), "cells", "interior cells along z", GH_FIELD(grid.nz)},
      {"grid", "Lx", gt(0), any(), "sigma", "box length along x", GH_FIELD(grid.Lx)},
      {"grid", "Ly", gt(0), any(), "sigma", "box length along y", GH_FIELD(grid.Ly)},
      {"grid", "Lz", gt(0), any(), "sigma", "box height: the ceiling's height above the plate",
       GH_FIELD(grid.Lz)},
      {"grid", "periodic_z", any(), any(), "-",
       "true: periodic in z too, no walls at all (verification in periodic boxes)",
       GH_FIELD(grid.periodic_z)},
      // [granular]
      {"granular", "e", gt(0), le(1), "-", "normal restitution coefficient of grain-grain collisions",
       GH_FIELD(granular.e)},
      {"granular", "nu_max", gt(0), lt(1), "-", "random close packing: the volume fraction where g0 diverges",
       GH_FIELD(granular.nu_max)},
      {"granular", "nu_cap", gt(0), lt_key("granular.nu_max"), "-",
       "g0 is exact up to nu_cap and continued linearly past it (C1), which keeps it finite past nu_max",
       GH_FIELD(granular.nu_cap)},
      {"granular", "sigma", gt(0), any(), "length", "grain diameter (1: lengths are in grain diameters)",
       GH_FIELD(granular.sigma)},
      {"granular", "ell_max", ge(0), any(), "sigma",
       "Knudsen limiter: mu, lambda, kappa are scaled by min(1, ell_max/ell); 0 = off",
       GH_FIELD(granular.ell_max)},
      // [drive]
      {"drive", "Gamma", ge(0), any(), "-", "peak plate acceleration / g", GH_FIELD(drive.Gamma)},
      {"drive", "fstar", gt(0), any(), "-", "dimensionless drive frequency f* = f sqrt(H/g)",
       GH_FIELD(drive.fstar)},
      {"drive", "H", gt(0), any(), "sigma",
       "layer depth N sigma^3/(Lx Ly): the grains per area are H/sigma^3", GH_FIELD(drive.H)},
      {"drive", "g", ge(0), any(), "sigma/t0^2",
       "gravity; 0 switches gravity and the drive off (verification)", GH_FIELD(drive.g)},
      // [walls]
      {"walls", "slip", any(), any(), "-", "tangential velocity condition at the plate and the ceiling",
       GH_FIELD(walls.slip)},
      {"walls", "thermal", any(), any(), "-",
       "adiabatic: dT/dz = 0 at the walls; inelastic: the inelastic-wall energy sink",
       GH_FIELD(walls.thermal)},
      {"walls", "e_wall", ge(0), le(1), "-", "wall restitution coefficient of the inelastic sink",
       GH_FIELD(walls.e_wall)},
      // [floors]
      {"floors", "nu_floor", gt(0), lt(0.1), "-",
       "positivity floor on the volume fraction (hits are counted, the added mass reported)",
       GH_FIELD(floors.nu_floor)},
      {"floors", "T_floor", gt(0), any(), "M g sigma",
       "positivity floor on the temperature (hits are counted)", GH_FIELD(floors.T_floor)},
      // [numerics]
      {"numerics", "integrator", any(), any(), "-",
       "euler: forward Euler (BD11's first order); rk2: SSP-RK2 (Heun)", GH_FIELD(numerics.integrator)},
      {"numerics", "limiter", any(), any(), "-", "slope limiter of the MUSCL reconstruction",
       GH_FIELD(numerics.limiter)},
      {"numerics", "riemann", any(), any(), "-", "approximate Riemann flux of the inviscid part",
       GH_FIELD(numerics.riemann)},
      {"numerics", "transport", any(), any(), "-",
       "viscous stress and heat flux on/off (off: inviscid Euler)", GH_FIELD(numerics.transport)},
      {"numerics", "collisional_loss", any(), any(), "-", "the collisional energy sink gamma on/off",
       GH_FIELD(numerics.collisional_loss)},
      {"numerics", "cfl", gt(0), le(1), "-", "safety factor C on the acoustic time-step limit",
       GH_FIELD(numerics.cfl)},
      {"numerics", "cfl_diffusive", gt(0), le(1), "-",
       "safety factor on the viscous, thermal and cooling limits", GH_FIELD(numerics.cfl_diffusive)},
      {"numerics", "parabolic", any(), any(), "-",
       "explicit: stress and heat flux in every stage, dt within their explicit limits; rkl2: RKL2 "
       "super-time-stepping of them (Strang split) and the exact local collisional cooling, so only "
       "sound sets dt",
       GH_FIELD(numerics.parabolic)},
      {"numerics", "sts_max_stages", ge(2), le(1000), "stages",
       "rkl2: at most this many stages per half step; dt is shortened so that it suffices",
       GH_FIELD(numerics.sts_max_stages)},
      {"numerics", "dt_growth", ge(1), le(10), "-", "dt grows by at most this factor per step",
       GH_FIELD(numerics.dt_growth)},
      {"numerics", "dt_min", gt(0), any(), "t0", "the run aborts when dt falls below this",
       GH_FIELD(numerics.dt_min)},
      // dt_max > dt_min > 0 implies dt_max > 0.
      {"numerics", "dt_max", gt_key("numerics.dt_min"), any(), "t0", "dt never exceeds this",
       GH_FIELD(numerics.dt_max)},
      // [init]
      {"init", "profile", any(), any(), "-",
       "hydrostatic: the elastic hydrostatic layer (brief 9.3); uniform: a uniform state at nu0 and T0",
       GH_FIELD(init.profile)},
      {"init", "T0", gt(0), any(), "M g sigma", "initial temperature", GH_FIELD(init.T0)},
      {"init", "nu0", gt(0), lt_key("granular.nu_max"), "-", "volume fraction of the uniform profile",
       GH_FIELD(init.nu0)},
      {"init", "perturbation", ge(0), le(0.5), "-", "relative size of the seeded random perturbation of n",
       GH_FIELD(init.perturbation)},
      // The upper end of seed is TOML's: integers are signed 64-bit.
      {"init", "seed", ge(0), any(), "-",
       "random seed: the same seed gives the same perturbation on every backend", GH_FIELD(init.seed)},
      // [problem] (the checks against the grid: config/problem_checks.cpp)
      {"problem", "name", any(), any(), "-",
       "shaken_layer: the [init] layer; riemann: the left and right states either side of position; "
       "uniform: the state (nu, ux, uy, uz, T) everywhere; sound_wave: a travelling adiabatic sound wave on "
       "it; shear_wave: a transverse velocity wave on it, which viscosity damps in place",
       GH_FIELD(problem.name)},
      {"problem", "direction", any(), any(), "-",
       "riemann: the normal of the interface; sound_wave, shear_wave: the direction the wave varies along",
       GH_FIELD(problem.direction)},
      {"problem", "position", gt(0), any(), "sigma",
       "riemann: the interface's coordinate along direction, inside the box; a cell whose centre lies "
       "below it holds the left state",
       GH_FIELD(problem.position)},
      {"problem", "left_nu", gt(0), lt_key("granular.nu_max"), "-", "riemann: volume fraction of the left state",
       GH_FIELD(problem.left.nu)},
      {"problem", "left_ux", any(), any(), "sigma/t0", "riemann: velocity of the left state, x component",
       GH_FIELD(problem.left.ux)},
      {"problem", "left_uy", any(), any(), "sigma/t0", "riemann: velocity of the left state, y component",
       GH_FIELD(problem.left.uy)},
      {"problem", "left_uz", any(), any(), "sigma/t0", "riemann: velocity of the left state, z component",
       GH_FIELD(problem.left.uz)},
      {"problem", "left_T", gt(0), any(), "M g sigma", "riemann: temperature of the left state",
       GH_FIELD(problem.left.T)},
      {"problem", "right_nu", gt(0), lt_key("granular.nu_max"), "-", "riemann: volume fraction of the right state",
       GH_FIELD(problem.right.nu)},
      {"problem", "right_ux", any(), any(), "sigma/t0", "riemann: velocity of the right state, x component",
       GH_FIELD(problem.right.ux)},
      {"problem", "right_uy", any(), any(), "sigma/t0", "riemann: velocity of the right state, y component",
       GH_FIELD(problem.right.uy)},
      {"problem", "right_uz", any(), any(), "sigma/t0", "riemann: velocity of the right state, z component",
       GH_FIELD(problem.right.uz)},
      {"problem", "right_T", gt(0), any(), "M g sigma", "riemann: temperature of the right state",
       GH_FIELD(problem.right.T)},
      {"problem", "nu", gt(0), lt_key("granular.nu_max"), "-",
       "uniform: the volume fraction; sound_wave, shear_wave: that of the state the wave travels on",
       GH_FIELD(problem.state.nu)},
      {"problem", "ux", any(), any(), "sigma/t0", "uniform, waves: velocity of the state, x component",
       GH_FIELD(problem.state.ux)},
      {"problem", "uy", any(), any(), "sigma/t0", "uniform, waves: velocity of the state, y component",
       GH_FIELD(problem.state.uy)},
      {"problem", "uz", any(), any(), "sigma/t0", "uniform, waves: velocity of the state, z component",
       GH_FIELD(problem.state.uz)},
      {"problem", "T", gt(0), any(), "M g sigma", "uniform, waves: temperature of the state",
       GH_FIELD(problem.state.T)},
      {"problem", "amplitude", gt(0), le(0.5), "-",
       "sound_wave: the relative pressure amplitude dp/p (dn/n and dT/T follow from the adiabat, both "
       "smaller); shear_wave: the transverse velocity amplitude over the sound speed, du/c (x -> uy, "
       "y -> uz, z -> ux)",
       GH_FIELD(problem.amplitude)},
      {"problem", "modes", ge(1), le(100000), "-",
       "sound_wave, shear_wave: whole wavelengths in the box along direction (wavelength = L/modes)",
       GH_FIELD(problem.modes)},
      // [run]
      {"run", "cycles", ge(0), any(), "cycles", "plate cycles to run (when drive.g > 0 and drive.Gamma > 0)",
       GH_FIELD(run.cycles)},
      {"run", "t_end", ge(0), any(), "t0", "or a time to run to; used when > 0", GH_FIELD(run.t_end)},
      {"run", "max_steps", ge(0), any(), "steps", "stop after this many steps; 0 = no limit",
       GH_FIELD(run.max_steps)},
      // [output]
      {"output", "dir", any(), any(), "path", "output folder; never overwritten without --overwrite",
       GH_FIELD(output.dir)},
      {"output", "snapshot_phase", ge(0), le(1), "cycles",
       "a snapshot every this fraction of a cycle; 0 = none", GH_FIELD(output.snapshot_phase)},
      {"output", "snapshot_from", ge(0), any(), "cycles",
       "phase snapshots only during cycles [snapshot_from, snapshot_to)", GH_FIELD(output.snapshot_from)},
      // snapshot_to > snapshot_from >= 0 implies snapshot_to > 0.
      {"output", "snapshot_to", gt_key("output.snapshot_from"), any(), "cycles", "end of the snapshot window",
       GH_FIELD(output.snapshot_to)},
      {"output", "snapshot_steps", ge(0), any(), "steps", "or a snapshot every N steps; 0 = off",
       GH_FIELD(output.snapshot_steps)},
      {"output", "history_steps", ge(0), any(), "steps", "a history line every N steps",
       GH_FIELD(output.history_steps)},
      {"output", "checkpoint_cycles", ge(0), any(), "cycles", "a checkpoint every this many cycles; 0 = off",
       GH_FIELD(output.checkpoint_cycles)},
      {"output", "wall_limit_s", ge(0), any(), "s (wall clock)",
       "checkpoint and stop after this wall-clock time; 0 = no limit", GH_FIELD(output.wall_limit_s)},
      {"output", "progress_s", gt(0), any(), "s (wall clock)", "a progress line every this many seconds",
       GH_FIELD(output.progress_s)},
  };
  return t;
}
#undef GH_FIELD

// The member of a const config. The accessors are written once, for SimConfig&; every caller of
// this function only reads through the result, so casting const away is safe.
FieldRef field_of(const KeyDef& d, const SimConfig& c) { return d.field(const_cast<SimConfig&>(c)); }

std::string full_name(const KeyDef& d) { return std::string(d.section) + "." + d.key; }

enum class Type { integer, real, boolean, string, choice };

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

Type type_of(const KeyDef& d) {
  static const SimConfig defaults{};
  return std::visit(
      Overloaded{[](int*) { return Type::integer; }, [](long*) { return Type::integer; },
                 [](std::uint64_t*) { return Type::integer; }, [](double*) { return Type::real; },
                 [](bool*) { return Type::boolean; }, [](std::string*) { return Type::string; },
                 [](const ChoiceRef&) { return Type::choice; }},
      field_of(d, defaults));
}

const Choices* choices_of(const KeyDef& d) {
  static const SimConfig defaults{};
  const FieldRef f = field_of(d, defaults);
  const ChoiceRef* r = std::get_if<ChoiceRef>(&f);
  return r ? r->choices : nullptr;
}

const SectionDef* find_section(std::string_view name) {
  for (const SectionDef& s : sections())
    if (name == s.name) return &s;
  return nullptr;
}

const KeyDef* find_key(std::string_view section, std::string_view key) {
  for (const KeyDef& d : key_table())
    if (section == d.section && key == d.key) return &d;
  return nullptr;
}

const KeyDef* find_key(std::string_view full) {
  const auto dot = full.find('.');
  if (dot == std::string_view::npos) return nullptr;
  return find_key(full.substr(0, dot), full.substr(dot + 1));
}

// ============================================================================================
// Formatting numbers (locale-independent: <charconv>, never printf or streams)
// ============================================================================================

// Shortest text that reads back to the same double. TOML needs a '.' or an exponent to make it
// a float, so "168" becomes "168.0"; integral values below 1e15 are written in full ("100000.0",
// not "1e+05"), which is exact because they are below 2^53.
std::string toml_double(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) {
    if (x == 0.0) return std::signbit(x) ? "-0.0" : "0.0";
    return std::to_string(static_cast<long long>(x)) + ".0";
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf and nan
  return s;
}

// The same for people: bounds in messages and docs read "(0, 1]", not "(0.0, 1.0]".
std::string plain_double(double x) {
  std::string s = toml_double(x);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string toml_string(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (u < 0x20 || u == 0x7f) {  // TOML forbids raw control characters in strings
          out += "\\u00";
          out += hex[u >> 4];
          out += hex[u & 15];
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

// A member's value as TOML text.
std::string format_value(const KeyDef& d, const SimConfig& c) {
  return std::visit(
      Overloaded{[](int* p) { return std::to_string(*p); }, [](long* p) { return std::to_string(*p); },
                 [](std::uint64_t* p) { return std::to_string(*p); },
                 [](double* p) { return toml_double(*p); },
                 [](bool* p) { return std::string(*p ? "true" : "false"); },
                 [](std::string* p) { return toml_string(*p); },
                 [](const ChoiceRef& r) {
                   const int v = r.get(r.target);
                   for (const Choice& ch : *r.choices)
                     if (ch.value == v) return toml_string(ch.name);
                   return std::to_string(v);  // not a valid value; validate() reports it
                 }},
      field_of(d, c));
}

// ============================================================================================
// Allowed values, in words (shared by messages and docs)
// ============================================================================================

// An end at the largest double reads "inf" (no 309-digit numbers in messages).
std::string bound_text(const Bound& b) {
  if (b.other) return b.other;
  if (std::fabs(b.value) >= std::numeric_limits<double>::max()) return b.value < 0 ? "-inf" : "inf";
  return plain_double(b.value);
}

// "(0, 1]", "> 0", "<= 1", or "" when unbounded.
std::string range_text(const KeyDef& d) {
  const Bound& lo = d.lo;
  const Bound& hi = d.hi;
  if (lo.kind != Bound::none && hi.kind != Bound::none)
    return std::string(lo.kind == Bound::open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) +
           (hi.kind == Bound::open ? ")" : "]");
  if (lo.kind != Bound::none) return (lo.kind == Bound::open ? "> " : ">= ") + bound_text(lo);
  if (hi.kind != Bound::none) return (hi.kind == Bound::open ? "< " : "<= ") + bound_text(hi);
  return "";
}

std::string choice_list(const Choices& cs) {
  std::string s;
  for (const Choice& ch : cs) s += (s.empty() ? "" : ", ") + toml_string(ch.name);
  return s;
}

// "must be an integer in [1, 100000]", "must be one of "euler", "rk2"", ...
std::string must_be(const KeyDef& d, bool finite = false) {
  std::string range = range_text(d);
  if (!range.empty()) range = (range[0] == '(' || range[0] == '[' ? " in " : " ") + range;
  switch (type_of(d)) {
    case Type::integer: return "must be an integer" + range;
    case Type::real: return std::string("must be a ") + (finite ? "finite " : "") + "number" + range;
    case Type::boolean: return "must be true or false";
    case Type::string: return "must be a non-empty string";
    case Type::choice: return "must be one of " + choice_list(*choices_of(d));
  }
  return "";
}

// ============================================================================================
// 2. The TOML-subset reader: values
// ============================================================================================

// A scalar as written. `word` is anything else that is not a TOML value (e.g. free_slip without
// quotes); it is kept so that the message can say what to write instead.
struct Value {
  enum class Kind { integer, real, boolean, string, word };
  Kind kind = Kind::word;
  std::int64_t i = 0;
  double d = 0.0;
  bool b = false;
  std::string s;
};

const char* kind_words(Value::Kind k) {
  switch (k) {
    case Value::Kind::integer: return "an integer";
    case Value::Kind::real: return "a float";
    case Value::Kind::boolean: return "a boolean";
    case Value::Kind::string: return "a string";
    case Value::Kind::word: return "a bare word";
  }
  return "";
}

bool is_space(char ch) { return ch == ' ' || ch == '\t'; }
bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }
bool is_bare_key_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || is_digit(ch) || ch == '_' || ch == '-';
}

std::string_view trim_left(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  return s;
}
std::string_view trim(std::string_view s) {
  s = trim_left(s);
  while (!s.empty() && (is_space(s.back()) || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

// The result of reading one value: `end` is where the value stops in the text; `error` is empty
// on success, else the reason (the caller adds the key and location).
struct Parsed {
  Value v;
  std::size_t end = 0;
  std::string error;
};

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// A TOML basic string "..." starting at text[0] == '"', with the standard escapes.
Parsed parse_string(std::string_view text) {
  Parsed r;
  r.v.kind = Value::Kind::string;
  if (text.substr(0, 3) == "\"\"\"") {
    r.error = "multi-line strings (\"\"\") are not supported";
    return r;
  }
  std::size_t p = 1;
  while (p < text.size()) {
    const char ch = text[p];
    if (ch == '"') {
      r.end = p + 1;
      return r;
    }
    if (ch == '\\') {
      if (p + 1 >= text.size()) break;
      const char esc = text[p + 1];
      p += 2;
      switch (esc) {
        case '"': r.v.s += '"'; break;
        case '\\': r.v.s += '\\'; break;
        case 'n': r.v.s += '\n'; break;
        case 't': r.v.s += '\t'; break;
        case 'r': r.v.s += '\r'; break;
        case 'b': r.v.s += '\b'; break;
        case 'f': r.v.s += '\f'; break;
        case 'u':
        case 'U': {
          const std::size_t n = esc == 'u' ? 4 : 8;
          std::uint32_t cp = 0;
          const char* first = text.data() + p;
          const auto res = std::from_chars(first, first + std::min(n, text.size() - p), cp, 16);
          if (res.ec != std::errc() || res.ptr != first + n || cp > 0x10FFFF ||
              (cp >= 0xD800 && cp <= 0xDFFF)) {
            r.error = std::string("invalid escape \\") + esc + " in string (needs " + std::to_string(n) +
                      " hex digits of a Unicode scalar value)";
            return r;
          }
          append_utf8(r.v.s, cp);
          p += n;
          break;
        }
        default: r.error = std::string("invalid escape \\") + esc + " in string"; return r;
      }
      continue;
    }
    if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t') || ch == 0x7f) {
      r.error = "control character in string (write it as an escape such as \\t)";
      return r;
    }
    r.v.s += ch;
    ++p;
  }
  r.error = "unterminated string (no closing \")";
  return r;
}

// TOML's number grammar: optional sign, an integer part without leading zeros, an optional
// fraction and exponent, '_' only between digits. Writes the number without '_' and '+' (the
// form from_chars reads) into `clean`; returns false when the text is not such a number.
bool scan_number(std::string_view t, std::string& clean, bool& is_float) {
  std::size_t p = 0;
  clean.clear();
  is_float = false;
  auto digits = [&]() {
    if (p >= t.size() || !is_digit(t[p])) return false;
    while (p < t.size()) {
      if (is_digit(t[p])) {
        clean += t[p++];
      } else if (t[p] == '_' && p + 1 < t.size() && is_digit(t[p + 1]) && is_digit(t[p - 1])) {
        ++p;
      } else {
        break;
      }
    }
    return true;
  };
  if (p < t.size() && (t[p] == '+' || t[p] == '-')) {
    if (t[p] == '-') clean += '-';
    ++p;
  }
  const std::size_t int_start = clean.size();
  if (!digits()) return false;
  if (clean[int_start] == '0' && clean.size() - int_start > 1) return false;  // leading zero
  if (p < t.size() && t[p] == '.') {
    clean += t[p++];
    if (!digits()) return false;
    is_float = true;
  }
  if (p < t.size() && (t[p] == 'e' || t[p] == 'E')) {
    clean += t[p++];
    if (p < t.size() && (t[p] == '+' || t[p] == '-')) clean += t[p++];
    if (!digits()) return false;
    is_float = true;
  }
  return p == t.size();
}

// One bare token (up to white space or '#'): a boolean, a number, or a `word`.
Parsed parse_token(std::string_view text) {
  Parsed r;
  std::size_t end = 0;
  while (end < text.size() && !is_space(text[end]) && text[end] != '#') ++end;
  r.end = end;
  const std::string_view tok = text.substr(0, end);
  if (tok == "true" || tok == "false") {
    r.v.kind = Value::Kind::boolean;
    r.v.b = tok == "true";
    return r;
  }
  if (tok == "inf" || tok == "+inf" || tok == "-inf" || tok == "nan" || tok == "+nan" || tok == "-nan") {
    r.v.kind = Value::Kind::real;
    r.v.d =
        tok[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    if (tok.find("nan") != std::string_view::npos) r.v.d = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const bool looks_numeric = !tok.empty() && (is_digit(tok[0]) || tok[0] == '.' ||
                                              ((tok[0] == '+' || tok[0] == '-') && tok.size() > 1));
  if (!looks_numeric) {
    r.v.kind = Value::Kind::word;
    r.v.s = std::string(tok);
    return r;
  }
  std::string clean;
  bool is_float = false;
  if (!scan_number(tok, clean, is_float)) {
    r.error = "not a valid TOML number";
    return r;
  }
  const char* first = clean.data();
  const char* last = first + clean.size();
  if (is_float) {
    r.v.kind = Value::Kind::real;
    const auto res = std::from_chars(first, last, r.v.d);
    if (res.ec != std::errc() || res.ptr != last) r.error = "the number is outside the range of a double";
  } else {
    r.v.kind = Value::Kind::integer;
    const auto res = std::from_chars(first, last, r.v.i);
    if (res.ec != std::errc() || res.ptr != last) r.error = "the integer does not fit in 64 bits";
  }
  return r;
}

// Any value that may follow '=' in a file.
Parsed parse_value(std::string_view text) {
  Parsed r;
  if (text.empty() || text[0] == '#') {
    r.error = "missing value after '='";
    return r;
  }
  switch (text[0]) {
    case '"': return parse_string(text);
    case '\'': r.error = "literal strings ('...') are not supported; use double quotes"; return r;
    case '[': r.error = "arrays are not supported"; return r;
    case '{': r.error = "inline tables are not supported"; return r;
    default: return parse_token(text);
  }
}

// ============================================================================================
// Suggestions for typos
// ============================================================================================

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const auto lower = [](char ch) { return (ch >= 'A' && ch <= 'Z') ? char(ch - 'A' + 'a') : ch; };
      const std::size_t sub = diag + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      diag = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, sub});
    }
  }
  return row[b.size()];
}

// The closest candidate within two edits (case ignored), or "" when none is close.
std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 3;
  for (const std::string& c : candidates) {
    const std::size_t dist = edit_distance(word, c);
    if (dist < best_d && dist < c.size()) {  // never suggest a name that shares no letter
      best_d = dist;
      best = c;
    }
  }
  return best;
}

std::vector<std::string> section_names() {
  std::vector<std::string> v;
  for (const SectionDef& s : sections()) v.push_back(s.name);
  return v;
}

std::vector<std::string> keys_of(std::string_view section) {
  std::vector<std::string> v;
  for (const KeyDef& d : key_table())
    if (section == d.section) v.push_back(d.key);
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string unknown_section_message(std::string_view name) {
  std::string hint = closest(name, section_names());
  hint = hint.empty() ? "" : "did you mean [" + hint + "]? ";
  return "unknown section [" + std::string(name) + "] (" + hint + "sections: " + join(section_names()) + ")";
}

std::string unknown_key_message(std::string_view section, std::string_view key) {
  // A key of another section beats a near miss here: "e" in [drive] is granular.e, not drive.H.
  std::string hint;
  for (const KeyDef& d : key_table())
    if (key == d.key) hint = "'" + std::string(key) + "' is a key of [" + d.section + "]; ";
  if (hint.empty()) {
    hint = closest(key, keys_of(section));
    if (!hint.empty()) hint = "did you mean '" + std::string(section) + "." + hint + "'? ";
  }
  return "unknown key '" + std::string(section) + "." + std::string(key) + "' (" + hint + "keys of [" +
         std::string(section) + "]: " + join(keys_of(section)) + ")";
}

// ============================================================================================
// 3. Assignment, checks and the parser state
// ============================================================================================

[[noreturn]] void fail(const std::string& where, const std::string& message) {
  throw ConfigError(where.empty() ? message : where + ": " + message);
}

// Whether x satisfies a numeric bound (bounds on other keys are resolved by the caller).
bool satisfies(const Bound& b, bool lower, double x, double bound) {
  switch (b.kind) {
    case Bound::none: return true;
    case Bound::open: return lower ? x > bound : x < bound;
    case Bound::closed: return lower ? x >= bound : x <= bound;
  }
  return true;
}

// Checks x against the numeric ends of d's range (not the ends set by other keys).
bool in_numeric_range(const KeyDef& d, double x) {
  return (d.lo.other || satisfies(d.lo, true, x, d.lo.value)) &&
         (d.hi.other || satisfies(d.hi, false, x, d.hi.value));
}

// `head` is "grid.nx = -3": the key and the value as written.
void check_number(const KeyDef& d, double x, const std::string& head, const std::string& where) {
  if (!std::isfinite(x)) fail(where, head + " is out of range: " + must_be(d, true));
  if (!in_numeric_range(d, x)) fail(where, head + " is out of range: " + must_be(d));
}

template <class T>
void store_integer(T* p, const KeyDef& d, const Value& v, const std::string& head, const std::string& where) {
  if (v.kind != Value::Kind::integer)
    fail(where, head + ": " + must_be(d) + " (got " + kind_words(v.kind) + ")");
  check_number(d, static_cast<double>(v.i), head, where);
  // The table's bounds keep values inside T; this guards a row whose bounds forgot to.
  if constexpr (std::is_unsigned_v<T>) {
    if (v.i < 0) fail(where, head + " is out of range: " + must_be(d));
  } else {
    if (v.i < std::numeric_limits<T>::min() || v.i > std::numeric_limits<T>::max())
      fail(where, head + " is out of range: " + must_be(d));
  }
  *p = static_cast<T>(v.i);
}

// Stores v into d's member of c after the type and numeric range checks. In a file a string is
// always quoted; `bare_strings` (for --set) lets a `word` stand for a string.
void assign(const KeyDef& d, SimConfig& c, const Value& v, const std::string& raw, const std::string& where,
            bool bare_strings) {
  const std::string head = full_name(d) + " = " + raw;
  const bool is_text = v.kind == Value::Kind::string || (bare_strings && v.kind == Value::Kind::word);
  const auto wrong_type = [&]() {
    std::string why = " (got " + std::string(kind_words(v.kind)) + ")";
    const Type t = type_of(d);
    if (v.kind == Value::Kind::word && (t == Type::string || t == Type::choice))
      why = " (strings are written in double quotes: " + toml_string(v.s) + ")";
    fail(where, head + ": " + must_be(d) + why);
  };
  std::visit(Overloaded{[&](int* p) { store_integer(p, d, v, head, where); },
                        [&](long* p) { store_integer(p, d, v, head, where); },
                        [&](std::uint64_t* p) { store_integer(p, d, v, head, where); },
                        [&](double* p) {
                          // Integers are fine for a float key (Lx = 168).
                          if (v.kind == Value::Kind::integer) {
                            *p = static_cast<double>(v.i);
                          } else if (v.kind == Value::Kind::real) {
                            *p = v.d;
                          } else {
                            wrong_type();
                          }
                          check_number(d, *p, head, where);
                        },
                        [&](bool* p) {
                          if (v.kind != Value::Kind::boolean) wrong_type();
                          *p = v.b;
                        },
                        [&](std::string* p) {
                          if (!is_text) wrong_type();
                          if (v.s.empty()) fail(where, head + ": " + must_be(d));
                          *p = v.s;
                        },
                        [&](const ChoiceRef& r) {
                          if (!is_text) wrong_type();
                          for (const Choice& ch : *r.choices) {
                            if (v.s == ch.name) {
                              r.set(r.target, ch.value);
                              return;
                            }
                          }
                          fail(where, head + ": " + must_be(d));
                        }},
             d.field(c));
}

// Where a key got its value: "file.toml:12" or "--set grid.nx=64"; `order` says which came last.
struct SetAt {
  std::string where;
  std::string raw;
  int order = 0;
};
using SetMap = std::map<const KeyDef*, SetAt>;

// A number held by a numeric member.
double number_of(const KeyDef& d, const SimConfig& c) {
  return std::visit(Overloaded{[](int* p) { return double(*p); }, [](long* p) { return double(*p); },
                               [](std::uint64_t* p) { return double(*p); }, [](double* p) { return *p; },
                               [](auto) { return 0.0; }},
                    field_of(d, c));
}

// A key's value for a message: as written where it was set, else as to_toml writes it.
std::string shown(const KeyDef& d, const SimConfig& c, const SetMap* set) {
  if (set) {
    const auto it = set->find(&d);
    if (it != set->end()) return it->second.raw;
  }
  return format_value(d, c);
}

// The checks of one key that need no other key (the parser did them already for what it read;
// validate() needs them for configs built in code).
void check_own(const KeyDef& d, const SimConfig& c, const std::string& head) {
  std::visit(Overloaded{[&](std::uint64_t* p) {
                          if (*p > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
                            fail("",
                                 head + " is out of range: " + must_be(d) + " (and a 64-bit signed integer)");
                        },
                        [&](std::string* p) {
                          if (p->empty()) fail("", head + ": " + must_be(d));
                        },
                        [&](const ChoiceRef& r) {
                          const int v = r.get(r.target);
                          for (const Choice& ch : *r.choices)
                            if (ch.value == v) return;
                          fail("", full_name(d) + " holds an invalid enum value (" + std::to_string(v) +
                                       "): " + must_be(d));
                        },
                        [](bool*) {}, [&](auto*) { check_number(d, number_of(d, c), head, ""); }},
             field_of(d, c));
}

// One end of d's range that is another key's value, e.g. nu_cap < nu_max. The message is
// placed at whichever of the two keys was set last: that setting made the pair inconsistent.
void check_against_other(const KeyDef& d, const Bound& b, bool lower, const SimConfig& c, const SetMap* set) {
  const KeyDef* other = find_key(b.other);
  const double x = number_of(d, c);
  const double y = number_of(*other, c);
  if (satisfies(b, lower, x, y)) return;
  const SetAt* mine = nullptr;
  const SetAt* theirs = nullptr;
  if (set) {
    const auto a = set->find(&d);
    const auto o = set->find(other);
    mine = a == set->end() ? nullptr : &a->second;
    theirs = o == set->end() ? nullptr : &o->second;
  }
  const SetAt* blamed = (theirs && (!mine || theirs->order > mine->order)) ? theirs : mine;
  // Where the other key's value came from, unless the message is already placed there.
  std::string mine_note, their_note;
  if (set) {
    mine_note = mine ? "" : " (default)";
    their_note = theirs ? (theirs == blamed ? "" : " (" + theirs->where + ")") : " (default)";
  }
  fail(blamed ? blamed->where : "", full_name(d) + " = " + shown(d, c, set) + mine_note +
                                        " is out of range: " + must_be(d) + "; " + b.other + " = " +
                                        shown(*other, c, set) + their_note);
}

void check_config(const SimConfig& c, const SetMap* set) {
  for (const KeyDef& d : key_table()) {
    const auto it = set ? set->find(&d) : SetMap::const_iterator{};
    const bool was_set = set && it != set->end();
    const std::string head = full_name(d) + " = " + shown(d, c, set);
    try {
      check_own(d, c, head);
    } catch (const ConfigError& e) {
      fail(was_set ? it->second.where : "", e.what());
    }
  }
  for (const KeyDef& d : key_table()) {
    if (d.lo.other) check_against_other(d, d.lo, true, c, set);
    if (d.hi.other) check_against_other(d, d.hi, false, c, set);
  }
  check_problem(c, [set](const char* key) {
    const auto it = set ? set->find(find_key(key)) : SetMap::const_iterator{};
    return set && it != set->end() ? it->second.where : std::string();
  });
}

// The state of one parse: the config so far and where each key was set.
class Parser {
 public:
  void read_text(const std::string& text, const std::string& name);
  void apply_override(const std::string& override_text);
  SimConfig finish() {
    check_config(config_, &set_);
    return config_;
  }

 private:
  const SectionDef* read_header(std::string_view line, const std::string& where, int lineno);
  void read_assignment(std::string_view line, const SectionDef* section, const std::string& where);
  void record(const KeyDef& d, const std::string& where, const std::string& raw) {
    set_[&d] = SetAt{where, raw, ++order_};
  }

  SimConfig config_;
  SetMap set_;
  int order_ = 0;
  std::map<std::string, int> header_lines_;  // section -> line of its header (TOML forbids repeats)
};

const SectionDef* Parser::read_header(std::string_view line, const std::string& where, int lineno) {
  if (line.substr(0, 2) == "[[") {
    const std::string_view shown_header = trim(line.substr(0, line.find('#')));
    fail(where, "arrays of tables are not supported: " + std::string(shown_header));
  }
  const auto close = line.find(']');
  if (close == std::string_view::npos)
    fail(where, "unterminated section header '" + std::string(trim(line)) + "'");
  const std::string_view name = trim(line.substr(1, close - 1));
  const std::string_view tail = trim_left(line.substr(close + 1));
  if (!tail.empty() && tail[0] != '#')
    fail(where, "unexpected text after section header [" + std::string(name) + "]: '" +
                    std::string(trim(tail)) + "'");
  if (name.find('.') != std::string_view::npos)
    fail(where, "nested tables are not supported: [" + std::string(name) +
                    "] (sections: " + join(section_names()) + ")");
  const SectionDef* s = find_section(name);
  if (!s) fail(where, unknown_section_message(name));
  const auto [it, fresh] = header_lines_.emplace(s->name, lineno);
  if (!fresh)
    fail(where, "section [" + std::string(s->name) + "] appears twice (first at line " +
                    std::to_string(it->second) + ")");
  return s;
}

void Parser::read_assignment(std::string_view line, const SectionDef* section, const std::string& where) {
  std::size_t p = 0;
  while (p < line.size() && is_bare_key_char(line[p])) ++p;
  const std::string key(line.substr(0, p));
  const std::string in_section = section ? std::string(" in [") + section->name + "]" : "";
  if (key.empty()) {
    if (line[0] == '"' || line[0] == '\'') fail(where, "quoted keys are not supported" + in_section);
    if (line[0] == '=') fail(where, "missing key before '='" + in_section);
    fail(where, "cannot parse line" + in_section + ": expected 'key = value', got '" +
                    std::string(trim(line)) + "'");
  }
  std::string_view rest = trim_left(line.substr(p));
  if (!rest.empty() && rest[0] == '.')
    fail(where, "dotted keys are not supported" + in_section + ": '" +
                    std::string(trim(line.substr(0, line.find('=')))) + "'");
  if (rest.empty() || rest[0] != '=')
    fail(where, "cannot parse line" + in_section + ": expected 'key = value', got '" +
                    std::string(trim(line)) + "'");
  if (!section) {
    std::string home;
    for (const KeyDef& d : key_table())
      if (key == d.key) home = std::string(" (it belongs in [") + d.section + "])";
    fail(where, "key '" + key + "' is outside any section" + home + "; put it under a [section] header");
  }
  const KeyDef* d = find_key(section->name, key);
  if (!d) fail(where, unknown_key_message(section->name, key));
  const std::string name = full_name(*d);

  const std::string_view text = trim_left(rest.substr(1));
  const Parsed parsed = parse_value(text);
  if (!parsed.error.empty()) {
    const bool quoted = !text.empty() && text[0] == '"';  // a '#' inside a string is no comment
    const std::string_view shown_text = trim(text.substr(0, quoted ? text.size() : text.find('#')));
    if (shown_text.empty()) fail(where, name + ": " + parsed.error);
    fail(where, name + " = " + std::string(shown_text) + ": " + parsed.error);
  }
  const std::string raw(text.substr(0, parsed.end));
  const std::string_view tail = trim_left(text.substr(parsed.end));
  if (!tail.empty() && tail[0] != '#')
    fail(where, name + " = " + raw + ": unexpected text after the value: '" + std::string(trim(tail)) + "'");
  const auto prev = set_.find(d);
  if (prev != set_.end()) fail(where, name + " is set twice (first at " + prev->second.where + ")");
  assign(*d, config_, parsed.v, raw, where, false);
  record(*d, where, raw);
}

// A line as readable ASCII for a message: printable characters as they are, every other byte as
// \xNN; at most `limit` bytes of the line.
std::string escaped(std::string_view line, std::size_t limit = 60) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (std::size_t p = 0; p < line.size() && p < limit; ++p) {
    const auto u = static_cast<unsigned char>(line[p]);
    if (u >= 0x20 && u < 0x7f) {
      out += line[p];
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return line.size() > limit ? out + "..." : out;
}

// The length of the valid UTF-8 sequence at s[p], or 0 when it is not one (overlong forms and
// surrogates included).
std::size_t utf8_length(std::string_view s, std::size_t p) {
  const auto b = [&](std::size_t i) { return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u; };
  const unsigned c = b(p);
  const auto cont = [&](std::size_t i) { return (b(i) & 0xC0u) == 0x80u; };
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(p + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
    return b(p + 1) >= lo && b(p + 1) <= hi && cont(p + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
    return b(p + 1) >= lo && b(p + 1) <= hi && cont(p + 2) && cont(p + 3) ? 4 : 0;
  }
  return 0;
}

// TOML files are UTF-8 text without control characters other than tab (comments included). A NUL
// byte or binary garbage gets the line, the column, the byte found and the line as it reads.
void check_text(std::string_view line, const std::string& where) {
  for (std::size_t p = 0; p < line.size();) {
    const auto u = static_cast<unsigned char>(line[p]);
    char what[96];
    if ((u < 0x20 && u != '\t') || u == 0x7f) {
      std::snprintf(what, sizeof what, "%s (byte 0x%02X) at column %zu", u == 0 ? "NUL character" : "control character",
                    u, p + 1);
    } else {
      const std::size_t n = utf8_length(line, p);
      if (n > 0) {
        p += n;
        continue;
      }
      std::snprintf(what, sizeof what, "byte 0x%02X at column %zu is not valid UTF-8", u, p + 1);
    }
    fail(where, std::string(what) + ": a config file must be UTF-8 text (is this a binary file?); the line reads '" +
                    escaped(line) + "'");
  }
}

void Parser::read_text(const std::string& text, const std::string& name) {
  const SectionDef* section = nullptr;
  std::size_t start = 0;
  int lineno = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + start, nl - start);
    start = nl + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);                // CRLF files
    if (lineno == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 BOM
    const std::string where = name + ":" + std::to_string(lineno);
    check_text(line, where);
    line = trim_left(line);
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = read_header(line, where, lineno);
    } else {
      read_assignment(line, section, where);
    }
  }
}

// "section.key=value": the value has the file's syntax, except that a string may be a bare word
// (--set walls.slip=free_slip), since shells make quotes awkward.
void Parser::apply_override(const std::string& override_text) {
  const std::string where = "--set " + override_text;
  const auto eq = override_text.find('=');
  const std::string_view name =
      trim(std::string_view(override_text).substr(0, eq == std::string::npos ? override_text.size() : eq));
  const auto dot = name.find('.');
  if (eq == std::string::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == name.size() ||
      name.find('.', dot + 1) != std::string_view::npos)
    fail(where, "expected section.key=value, e.g. --set grid.nx=64");
  const std::string_view section = name.substr(0, dot);
  const std::string_view key = name.substr(dot + 1);
  if (!find_section(section)) fail(where, unknown_section_message(section));
  const KeyDef* d = find_key(section, key);
  if (!d) fail(where, unknown_key_message(section, key));

  const std::string_view text = trim(std::string_view(override_text).substr(eq + 1));
  const Type t = type_of(*d);
  Parsed parsed;
  if ((t == Type::string || t == Type::choice) && (text.empty() || text[0] != '"')) {
    parsed.v.kind = Value::Kind::string;  // a bare word, taken as written
    parsed.v.s = std::string(text);
    parsed.end = text.size();
  } else {
    parsed = parse_value(text);
    if (!parsed.error.empty()) {
      if (text.empty()) fail(where, full_name(*d) + ": " + parsed.error);
      fail(where, full_name(*d) + " = " + std::string(text) + ": " + parsed.error);
    }
    if (parsed.end != text.size())
      fail(where, full_name(*d) + " = " + std::string(text.substr(0, parsed.end)) +
                      ": unexpected text after the value: '" + std::string(trim(text.substr(parsed.end))) +
                      "'");
  }
  assign(*d, config_, parsed.v, std::string(text), where, true);
  record(*d, where, std::string(text));
}

// The whole file, or a ConfigError with the system's reason.
std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail("", "cannot read config file " + path + ": " + std::strerror(errno));
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  const int err = errno;  // e.g. EISDIR: fopen opens a directory, the read fails
  std::fclose(f);
  if (bad) fail("", "cannot read config file " + path + ": " + std::strerror(err));
  return text;
}

// Markdown table cells may not contain '|'.
std::string cell(std::string s) {
  std::string out;
  for (const char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

const char* type_words(Type t) {
  switch (t) {
    case Type::integer: return "integer";
    case Type::real: return "float";
    case Type::boolean: return "boolean";
    case Type::string: return "string";
    case Type::choice: return "string";
  }
  return "";
}

std::string allowed_words(const KeyDef& d) {
  switch (type_of(d)) {
    case Type::boolean: return "`true`, `false`";
    case Type::string: return "non-empty";
    case Type::choice: {
      std::string s;
      for (const Choice& ch : *choices_of(d)) s += (s.empty() ? "`" : ", `") + toml_string(ch.name) + "`";
      return s;
    }
    case Type::integer:
      // An unsigned member still holds only what a TOML integer can say.
      if (std::holds_alternative<std::uint64_t*>(field_of(d, SimConfig{})))
        return range_text(d) + " (at most 2^63 - 1)";
      return range_text(d);
    case Type::real: return range_text(d);
  }
  return "";
}

}  // namespace

// ============================================================================================
// Public API
// ============================================================================================

SimConfig parse_config_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides) {
  Parser p;
  p.read_text(text, name);
  for (const std::string& o : overrides) p.apply_override(o);
  return p.finish();
}

SimConfig parse_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_config_text(read_file(path), path, overrides);
}

void validate(const SimConfig& c) { check_config(c, nullptr); }

std::string to_toml(const SimConfig& c) {
  std::string out = "# granhydro run configuration: every key (docs/config.md describes them)\n";
  for (const SectionDef& s : sections()) {
    out += std::string("\n[") + s.name + "]\n";
    for (const KeyDef& d : key_table())
      if (std::string_view(d.section) == s.name)
        out += std::string(d.key) + " = " + format_value(d, c) + "\n";
  }
  return out;
}

std::string config_reference_markdown() {
  static const SimConfig defaults{};
  std::string md;
  md += "# Run configuration reference\n\n";
  md +=
      "<!-- Generated from the key table in src/config/config_file.cpp by config_reference_markdown();\n"
      "     regenerate with `cmake --build --preset openmp --target config_doc_update`.\n"
      "     The config_tests suite fails while this file and the table disagree. -->\n\n";
  md +=
      "A run is described by a TOML file and, optionally, `--set section.key=value` overrides.\n"
      "Every key is optional; a key left out keeps the default below. Each key `section.key` is the\n"
      "member `SimConfig::section.key` (include/granhydro/config/run_config.hpp).\n\n";
  md +=
      "Units: the grain mass M, the grain diameter sigma and gravity g are 1, so lengths are in grain\n"
      "diameters (`sigma`), times in `t0` = sqrt(sigma/g), temperatures (energies) in `M g sigma`;\n"
      "`-` marks a dimensionless number.\n\n";
  md +=
      "## File format\n\n"
      "A strict subset of TOML 1.0:\n\n"
      "- `[section]` headers (each at most once; no nested tables `[a.b]`, no `[[arrays]]`);\n"
      "- `key = value` lines, each key at most once, every key under a section header;\n"
      "- values: integers (`64`, `-3`, `1_000`), floats (`0.5`, `1e-6`, `2.5E+3`), `true` / `false`,\n"
      "  and \"double-quoted\" strings with TOML's escapes; no arrays, inline tables, dates or\n"
      "  'literal' strings;\n"
      "- `#` comments, on their own line or after a value; blank lines.\n\n"
      "An integer is accepted for a float key (`Lx = 168`); a float for an integer key, a string for\n"
      "a number, or a number for a boolean is an error. Any error stops the program with exit code 2\n"
      "and one line that names the file, the line, the key and what is allowed, e.g.\n\n"
      "    run.toml:12: grid.nx = -3 is out of range: must be an integer in [1, 100000]\n\n";
  md +=
      "## Overrides\n\n"
      "`--set section.key=value` (repeatable) changes one key after the file is read. Overrides are\n"
      "applied in the order given and take precedence over the file; a later `--set` of the same key\n"
      "wins. The value has the file's syntax, except that a string may also be written as a bare\n"
      "word: `--set walls.slip=free_slip` and `--set 'walls.slip=\"free_slip\"'` are the same.\n"
      "Errors name the override, e.g. `--set grid.nx=0: grid.nx = 0 is out of range: ...`.\n\n"
      "The checks across keys (`granular.nu_cap < granular.nu_max`, `init.nu0 < granular.nu_max`,\n"
      "`numerics.dt_max > numerics.dt_min`, `output.snapshot_to > output.snapshot_from`) run after\n"
      "all overrides, so an override may fix a pair that the file leaves inconsistent.\n\n"
      "Every output and checkpoint holds the fully resolved configuration in this format (all\n"
      "sections, all keys), which reads back to exactly the same configuration.\n";
  for (const SectionDef& s : sections()) {
    md += std::string("\n## [") + s.name + "]\n\n" + s.meaning + "\n\n";
    md += "| key | type | default | allowed | units | meaning |\n";
    md += "|---|---|---|---|---|---|\n";
    for (const KeyDef& d : key_table()) {
      if (std::string_view(d.section) != s.name) continue;
      md += "| `" + std::string(d.key) + "` | " + type_words(type_of(d)) + " | `" +
            cell(format_value(d, defaults)) + "` | " + cell(allowed_words(d)) + " | " + cell(d.units) +
            " | " + cell(d.meaning) + " |\n";
    }
  }
  return md;
}

}  // namespace granhydro
