// The rows of the key table (key_table.hpp): the sections, the spelling of every enum value, and
// one row per SimConfig member. Rows of a section stay together, in the order to_toml writes them
// and docs/config.md lists them. A new SimConfig member needs its row here and an entry in the
// hand-written member list of tests/config/test_config_file.cpp, whose round-trip tests fail
// until both exist; then regenerate docs/config.md (target config_doc_update).
#include "key_table.hpp"

#include <type_traits>

namespace granhydro::config {
namespace {

// The spelling of every enum value; the order is the order shown in messages and docs.
const Choices& choices_for(Integrator) {
  static const Choices c{{"euler", int(Integrator::euler)}, {"rk2", int(Integrator::rk2)}};
  return c;
}
const Choices& choices_for(Parabolic) {
  static const Choices c{{"explicit", int(Parabolic::explicit_stages)}, {"rkl2", int(Parabolic::rkl2)}};
  return c;
}
const Choices& choices_for(Rkl2Kernel) {
  static const Choices c{
      {"auto", int(Rkl2Kernel::automatic)}, {"fused", int(Rkl2Kernel::fused)}, {"split", int(Rkl2Kernel::split)}};
  return c;
}
const Choices& choices_for(Limiter) {
  static const Choices c{{"minmod", int(Limiter::minmod)}, {"mc", int(Limiter::mc)}};
  return c;
}
const Choices& choices_for(Riemann) {
  static const Choices c{
      {"hll", int(Riemann::hll)}, {"rusanov", int(Riemann::rusanov)}, {"central", int(Riemann::central)}};
  return c;
}
const Choices& choices_for(WallSlip) {
  static const Choices c{{"no_slip", int(WallSlip::no_slip)}, {"free_slip", int(WallSlip::free_slip)}};
  return c;
}
const Choices& choices_for(WallThermal) {
  static const Choices c{{"adiabatic", int(WallThermal::adiabatic)}, {"inelastic", int(WallThermal::inelastic)}};
  return c;
}
const Choices& choices_for(InitProfile) {
  static const Choices c{{"hydrostatic", int(InitProfile::hydrostatic)}, {"uniform", int(InitProfile::uniform)}};
  return c;
}
const Choices& choices_for(LayerMass) {
  static const Choices c{{"grains_per_area", int(LayerMass::grains_per_area)},
                         {"settled_depth", int(LayerMass::settled_depth)}};
  return c;
}
// A problem is spelled as its row of config/problem_list.hpp names it.
const Choices& choices_for(ProblemKind) {
#define GH_PROBLEM_SPELLING(name, set_up, checks) {#name, int(ProblemKind::name)},
  static const Choices c{GRANHYDRO_PROBLEMS(GH_PROBLEM_SPELLING)};
#undef GH_PROBLEM_SPELLING
  return c;
}
const Choices& choices_for(TransportClosure) {
  static const Choices c{{"jenkins_richman", int(TransportClosure::jenkins_richman)},
                         {"garzo_dufty", int(TransportClosure::garzo_dufty)}};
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
  return ChoiceRef{&e, &choices_for(E{}), [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
                   [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }};
}

}  // namespace

// The accessor of a member; a macro because a captureless lambda per row is the whole point.
#define GH_FIELD(member) [](SimConfig& c) { return to_ref(c.member); }

const std::vector<SectionDef>& sections() {
  static const std::vector<SectionDef> s{
      {"grid", "The box and its cells. z is vertical: the plate is at z = 0, the ceiling at z = Lz."},
      {"granular",
       "The constitutive model of Bougie & Duckert (2011): the Goldshtein equation of state for "
       "inelastic hard spheres, with Jenkins-Richman transport (BD11's) or Garzo-Dufty's "
       "(granular.closure; docs/closures.md)."},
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
      {"sweep",
       "The frequency sweep of `granhydro sweep` (BD11 Sec. IV; docs/sweep.md): one run per f* at the config's "
       "Gamma, in output.dir/fstar_<f*>/; `granhydro run` ignores this section. The sweep sets run.cycles, "
       "output.summary_cycles and the phase snapshots of each run itself."},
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
      {"grid", "ny", ge(1), le(100000), "cells", "interior cells along y; 1 is quasi-2D (nx = ny = 1: a column)",
       GH_FIELD(grid.ny)},
      {"grid", "nz", ge(1), le(100000), "cells", "interior cells along z", GH_FIELD(grid.nz)},
      {"grid", "Lx", gt(0), any(), "sigma", "box length along x", GH_FIELD(grid.Lx)},
      {"grid", "Ly", gt(0), any(), "sigma", "box length along y", GH_FIELD(grid.Ly)},
      {"grid", "Lz", gt(0), any(), "sigma", "box height: the ceiling's height above the plate", GH_FIELD(grid.Lz)},
      {"grid", "periodic_z", any(), any(), "-",
       "true: periodic in z too, no walls at all (verification in periodic boxes)", GH_FIELD(grid.periodic_z)},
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
       "Knudsen limiter: mu, lambda, kappa (and the density-gradient heat-flux coefficient) are scaled by "
       "min(1, ell_max/ell); 0 = off",
       GH_FIELD(granular.ell_max)},
      {"granular", "closure", any(), any(), "-",
       "transport closure: jenkins_richman (BD11: Enskog coefficients with g0, the plain collisional loss) or "
       "garzo_dufty (Garzo & Dufty, PRE 59, 5895, 1999: inelastic Enskog in the first Sonine approximation, "
       "with the heat flux -mu grad n and the Sonine-corrected cooling rate); the EOS is the same for both "
       "(docs/closures.md)",
       GH_FIELD(granular.closure)},
      // [drive]
      {"drive", "Gamma", ge(0), any(), "-", "peak plate acceleration / g", GH_FIELD(drive.Gamma)},
      {"drive", "fstar", gt(0), any(), "-", "dimensionless drive frequency f* = f sqrt(H/g)", GH_FIELD(drive.fstar)},
      {"drive", "H", gt(0), any(), "sigma",
       "layer depth: sets f* = f sqrt(H/g) and lambda* = lambda/H; the mass it stands for is drive.mass",
       GH_FIELD(drive.H)},
      {"drive", "g", ge(0), any(), "sigma/t0^2", "gravity; 0 switches gravity and the drive off (verification)",
       GH_FIELD(drive.g)},
      {"drive", "mass", any(), any(), "-",
       "what H measures: grains_per_area, N sigma^3/(Lx Ly) (int nu dz = pi H/6); settled_depth, the depth of the "
       "layer at rest packed at nu_settled (int nu dz = nu_settled H)",
       GH_FIELD(drive.mass)},
      // At most the densest packing of spheres, pi/(3 sqrt 2) = 0.7405 (not granular.nu_max, the g0
      // model's parameter: a settled layer is not the gas's equation of state).
      {"drive", "nu_settled", gt(0), le(0.7405), "-",
       "settled_depth: the volume fraction of the layer at rest (0.6: a poured or gently shaken layer of "
       "spheres; 0.64: random close packing)",
       GH_FIELD(drive.nu_settled)},
      // [walls]
      {"walls", "slip", any(), any(), "-", "tangential velocity condition at the plate and the ceiling",
       GH_FIELD(walls.slip)},
      {"walls", "thermal", any(), any(), "-",
       "adiabatic: dT/dz = 0 at the walls; inelastic: the inelastic-wall energy sink", GH_FIELD(walls.thermal)},
      {"walls", "e_wall", ge(0), le(1), "-", "wall restitution coefficient of the inelastic sink",
       GH_FIELD(walls.e_wall)},
      {"walls", "viscous_pull", any(), any(), "-",
       "false: the wall only pushes (the total normal momentum flux through it is >= 0); true: the viscous "
       "normal stress may pull on a departing layer (a sensitivity test, not physics)",
       GH_FIELD(walls.viscous_pull)},
      // [floors]
      {"floors", "nu_floor", gt(0), lt(0.1), "-",
       "positivity floor on the volume fraction (hits are counted, the added mass reported)",
       GH_FIELD(floors.nu_floor)},
      {"floors", "T_floor", gt(0), any(), "M g sigma", "positivity floor on the temperature (hits are counted)",
       GH_FIELD(floors.T_floor)},
      // [numerics]
      {"numerics", "integrator", any(), any(), "-", "euler: forward Euler (BD11's first order); rk2: SSP-RK2 (Heun)",
       GH_FIELD(numerics.integrator)},
      {"numerics", "limiter", any(), any(), "-",
       "slope limiter of the MUSCL reconstruction (not used by riemann = central)", GH_FIELD(numerics.limiter)},
      {"numerics", "riemann", any(), any(), "-",
       "inviscid face flux: hll, rusanov (approximate Riemann solvers on the MUSCL states), or central: the mean "
       "of the two cells' own fluxes, no reconstruction (numerics.limiter unused), BD11's centred differences",
       GH_FIELD(numerics.riemann)},
      {"numerics", "transport", any(), any(), "-", "viscous stress and heat flux on/off (off: inviscid Euler)",
       GH_FIELD(numerics.transport)},
      {"numerics", "collisional_loss", any(), any(), "-", "the collisional energy sink gamma on/off",
       GH_FIELD(numerics.collisional_loss)},
      {"numerics", "cfl", gt(0), le(1), "-", "safety factor C on the acoustic time-step limit", GH_FIELD(numerics.cfl)},
      {"numerics", "cfl_diffusive", gt(0), le(1), "-", "safety factor on the viscous, thermal and cooling limits",
       GH_FIELD(numerics.cfl_diffusive)},
      {"numerics", "parabolic", any(), any(), "-",
       "explicit: stress and heat flux in every stage, dt within their explicit limits; rkl2: RKL2 "
       "super-time-stepping of them (Strang split) and the exact local collisional cooling, so only "
       "sound sets dt",
       GH_FIELD(numerics.parabolic)},
      {"numerics", "rkl2_kernel", any(), any(), "-",
       "auto: fused, on CPU cores and GPUs alike; fused: each RKL2 stage one kernel that forms the "
       "viscous fluxes of each cell's faces itself (half the bytes); split: every face's flux into "
       "memory, then the stage (one array less). The same numbers either way (docs/performance.md)",
       GH_FIELD(numerics.rkl2_kernel)},
      {"numerics", "sts_max_stages", ge(2), le(1000), "stages",
       "rkl2: at most this many stages per half step; dt is shortened so that it suffices",
       GH_FIELD(numerics.sts_max_stages)},
      {"numerics", "dt_growth", ge(1), le(10), "-", "dt grows by at most this factor per step",
       GH_FIELD(numerics.dt_growth)},
      {"numerics", "dt_min", gt(0), any(), "t0", "the run aborts when dt falls below this", GH_FIELD(numerics.dt_min)},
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
      {"init", "seed", ge(0), any(), "-", "random seed: the same seed gives the same perturbation on every backend",
       GH_FIELD(init.seed)},
      {"init", "mode", ge(0), any(), "-",
       "a single-mode seed: n *= 1 + mode_amplitude cos(2 pi mode x / Lx) (mode stripes); 0 = none",
       GH_FIELD(init.mode)},
      {"init", "mode_amplitude", ge(0), le(0.9), "-", "relative amplitude of the single-mode seed of n",
       GH_FIELD(init.mode_amplitude)},
      // [problem] (the checks against the grid: config/validate.cpp)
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
      {"run", "max_steps", ge(0), any(), "steps", "stop after this many steps; 0 = no limit", GH_FIELD(run.max_steps)},
      // [output]
      {"output", "dir", any(), any(), "path", "output folder; never overwritten without --overwrite",
       GH_FIELD(output.dir)},
      {"output", "snapshot_phase", ge(0), le(1), "cycles", "a snapshot every this fraction of a cycle; 0 = none",
       GH_FIELD(output.snapshot_phase)},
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
      {"output", "mass_fraction", ge(0), le(1), "-",
       "BD11's statistic: Ma_max, |dp/dz|_max, |dp/dx|_max are the largest values held by at least this "
       "fraction of the layer's mass (0: the maximum; 1: the minimum over cells with mass)",
       GH_FIELD(output.mass_fraction)},
      {"output", "summary_cycles", ge(0), le(100000), "cycles",
       "cycles_summary.csv: mean and standard deviation over the last N completed cycles (BD11: 6); 0 = none",
       GH_FIELD(output.summary_cycles)},
      // [sweep]
      {"sweep", "fstar_min", gt(0), any(), "-", "the first f* of the sweep", GH_FIELD(sweep.fstar_min)},
      {"sweep", "fstar_max", gt(0), any(), "-",
       "the last f*: the sweep runs fstar_min + i fstar_step for i = 0, 1, ... while <= fstar_max (at least "
       "fstar_min)",
       GH_FIELD(sweep.fstar_max)},
      {"sweep", "fstar_step", gt(0), any(), "-", "the spacing of the f* of the sweep", GH_FIELD(sweep.fstar_step)},
      {"sweep", "spinup_cycles", ge(0), any(), "cycles",
       "cycles run from the flat layer before the measurement (BD11: 250)", GH_FIELD(sweep.spinup_cycles)},
      {"sweep", "measured_cycles", ge(1), le(100000), "cycles",
       "cycles measured after the spin-up: the table's mean and standard deviation (BD11: 6)",
       GH_FIELD(sweep.measured_cycles)},
      {"sweep", "pattern_phase", ge(0), lt(1), "-",
       "ft mod 1 of the snapshot of each measured cycle from which the pattern is measured",
       GH_FIELD(sweep.pattern_phase)},
  };
  return t;
}
#undef GH_FIELD

// ---- questions asked of the table: which row, which type, which member ----

// The accessors are written once, for SimConfig&; every caller of this function only reads
// through the result, so casting const away is safe.
FieldRef field_of(const KeyDef& d, const SimConfig& c) { return d.field(const_cast<SimConfig&>(c)); }

std::string full_name(const KeyDef& d) { return std::string(d.section) + "." + d.key; }

Type type_of(const KeyDef& d) {
  static const SimConfig defaults{};
  return std::visit(Overloaded{[](int*) { return Type::integer; }, [](long*) { return Type::integer; },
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

double number_of(const KeyDef& d, const SimConfig& c) {
  return std::visit(
      Overloaded{[](int* p) { return double(*p); }, [](long* p) { return double(*p); },
                 [](std::uint64_t* p) { return double(*p); }, [](double* p) { return *p; }, [](auto) { return 0.0; }},
      field_of(d, c));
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

}  // namespace granhydro::config
