#pragma once
// Every physical and numerical parameter of a run, as plain data: the bottom of the house. The config
// reader (config/config_file.hpp) fills it; the solver builds its device-side structs from it
// (physics/granular.hpp's Granular, boundary/plate.hpp's Plate). Nothing here knows about files
// or Kokkos, so host-only code (config, io, the command-line program) includes it freely.
// Units: sigma = M = g = 1 (lengths in grain diameters, times in sqrt(sigma/g)).
#include <cstdint>
#include <string>

#include "granhydro/config/problem_list.hpp"

namespace granhydro {

enum class Integrator { euler, rk2 };  // forward Euler (BD11's first order) or SSP-RK2 (Heun)
// How the Navier-Stokes stress and heat flux advance: inside every stage of the integrator (dt then
// obeys their explicit limits), or by RKL2 super-time-stepping, Strang-split around the hyperbolic
// step (numerics/super_time_step.hpp), with the collisional loss integrated exactly per cell.
enum class Parabolic { explicit_stages, rkl2 };
// Which kernels take an RKL2 stage (numerics/super_time_step.hpp): the fused one, which forms the
// viscous fluxes of each cell's own faces in registers (about half the bytes a stage moves), or the
// split pair, every face's flux into memory and then the stage (one array of 12 doubles a cell
// less); automatic: fused on every backend (on host cores the faster in 3D, even with the split
// pair in quasi-2D: docs/performance.md). The same numbers either way.
enum class Rkl2Kernel { automatic, fused, split };
enum class Limiter { minmod, mc };  // slope limiter of the MUSCL reconstruction
// The inviscid face flux: an approximate Riemann solver on the MUSCL states, or central, the mean
// of the two cells' own fluxes (no reconstruction, no upwinding: BD11's centred differences, whose
// only dissipation is the physical one; docs/numerics.md).
enum class Riemann { hll, rusanov, central };
enum class WallSlip { no_slip, free_slip };       // tangential velocity condition at plate and ceiling
enum class WallThermal { adiabatic, inelastic };  // dT/dz = 0, or the inelastic-wall energy sink
enum class InitProfile { hydrostatic, uniform };  // brief §9.3 elastic layer, or a uniform state
// What drive.H measures: the grains per area, N sigma^3/(Lx Ly) (int nu dz = pi H/6), or the depth
// of the layer settled at rest at volume fraction drive.nu_settled (int nu dz = nu_settled H).
enum class LayerMass { grains_per_area, settled_depth };
// The problem set-up of a run (src/problems/, docs/problems.md): the shaken layer of [init], or one of
// the verification states of brief §9 (a Riemann problem, a uniform state, a linear wave). One value per
// row of config/problem_list.hpp, in its order.
#define GRANHYDRO_PROBLEM_KIND(name, set_up, checks) name,
enum class ProblemKind { GRANHYDRO_PROBLEMS(GRANHYDRO_PROBLEM_KIND) };
#undef GRANHYDRO_PROBLEM_KIND
enum class Axis { x, y, z };  // a coordinate direction: 0, 1, 2 as the grid counts them
// The transport closure (physics/closures.hpp): the viscosities, the heat-flux coefficients and
// the cooling rate. Jenkins-Richman is BD11's; Garzo-Dufty (PRE 59, 5895, 1999) is the inelastic
// Enskog theory in the first Sonine approximation (docs/closures.md). The EOS is the same for both.
enum class TransportClosure { jenkins_richman, garzo_dufty };

// The constitutive model's parameters (physics/granular.hpp's Granular is built from these). Their
// defaults are SimConfig's, the one place each is set.
struct GranularParams {
  double e;                  // normal restitution coefficient, 0 < e <= 1
  double nu_max;             // random close packing in g0
  double nu_cap;             // past nu_cap, g0 continues linearly: finite past nu_max
  double sigma;              // grain diameter
  double ell_max;            // Knudsen limiter: mu, lambda, kappa *= min(1, ell_max/ell); 0 = off
  TransportClosure closure;  // which transport coefficients and cooling rate (physics/closures.hpp)
};

struct GridConfig {
  int nx = 168, ny = 1, nz = 160;           // interior cells; ny = 1 is quasi-2D, nx = ny = 1 a column
  double Lx = 168.0, Ly = 1.0, Lz = 160.0;  // box lengths; Lz is the ceiling height above the plate
  bool periodic_z = false;                  // true: no walls at all (verification in periodic boxes)
};

struct DriveConfig {
  double Gamma = 2.2;                           // peak plate acceleration / g
  double fstar = 0.25;                          // f* = f sqrt(H/g)
  double H = 5.4;                               // layer depth (f* and lambda* are in units of it); its mass: `mass`
  double g = 1.0;                               // gravity (0 switches gravity and drive off, for verification)
  LayerMass mass = LayerMass::grains_per_area;  // H/sigma^3 grains per area, or H settled at nu_settled
  double nu_settled = 0.6;                      // settled_depth: the volume fraction of the layer at rest
};

// The grains per unit area the layer holds (sigma = 1): H, or nu_settled H / (pi/6).
inline double grains_per_area(const DriveConfig& d) {
  return d.mass == LayerMass::settled_depth ? 6.0 * d.nu_settled * d.H / 3.14159265358979323846 : d.H;
}

struct WallConfig {
  WallSlip slip = WallSlip::free_slip;  // frictionless grains on a smooth wall: no wall shear
  WallThermal thermal = WallThermal::adiabatic;
  double e_wall = 0.7;  // wall restitution for the inelastic sink
  // false (the physics): the wall only pushes, the total normal momentum flux through it is >= 0.
  // true lets the viscous normal stress pull on a departing layer (the sensitivity study of
  // docs/validation.md; boundary/wall_faces.hpp).
  bool viscous_pull = false;
};

struct FloorConfig {
  double nu_floor = 1e-6;  // positivity floor on the volume fraction (counted, mass reported)
  double T_floor = 1e-8;   // positivity floor on the temperature (counted)
};

struct NumericsConfig {
  Integrator integrator = Integrator::rk2;
  Limiter limiter = Limiter::mc;
  Riemann riemann = Riemann::hll;
  bool transport = true;         // viscous stress and heat flux on/off (off: inviscid Euler)
  bool collisional_loss = true;  // the gamma sink on/off
  double cfl = 0.4;              // safety factor C on the acoustic limit
  double cfl_diffusive = 0.8;    // safety factor on the viscous, thermal and cooling limits (docs/numerics.md)
  Parabolic parabolic = Parabolic::rkl2;
  Rkl2Kernel rkl2_kernel = Rkl2Kernel::automatic;
  int sts_max_stages = 40;  // RKL2 stages per half step at most; dt is shortened beyond that
  double dt_growth = 1.2;   // dt may grow at most by this factor per step
  double dt_min = 1e-10;    // abort when dt falls below this
  double dt_max = 1.0;      // never step further than this
  // Factor on the positivity limit dt <= 1/sum_d max(|u_d| + c)/dx_d (numerics/positivity). Not a
  // config key: 1 is the guarantee's bound; tests raise it to exercise the step retry.
  double positivity_cfl = 1.0;
  // RKL2 stages per half step held fixed (0: chosen each step from the limits). Not a config key:
  // the order tests hold it, because RKL2's error constant depends on s (-1/6 at s = 2, -0.06 at
  // s = 10), which would otherwise add its own variation to the observed order.
  int sts_fixed_stages = 0;
};

// RKL2 needs its own arrays only when there is a parabolic part to step.
inline bool uses_super_time_stepping(const NumericsConfig& n) { return n.parabolic == Parabolic::rkl2 && n.transport; }

struct InitConfig {
  InitProfile profile = InitProfile::hydrostatic;
  double T0 = 1.0;             // initial temperature
  double nu0 = 0.1;            // volume fraction of the uniform profile
  double perturbation = 1e-3;  // relative size of the seeded random perturbation of n
  std::uint64_t seed = 1;      // same seed, same perturbation, on every backend
  // A single-mode seed of n: the factor 1 + mode_amplitude cos(2 pi mode x / Lx) (mode 0: none),
  // on top of the random perturbation, to start from a chosen stripe count.
  int mode = 0;
  double mode_amplitude = 0.1;
};

// A primitive state of the gas: volume fraction, velocity, temperature.
struct FlowState {
  double nu;          // volume fraction, 0 < nu < nu_max
  double ux, uy, uz;  // velocity
  double T;           // granular temperature, > 0
};

// The [problem] keys. Each problem reads only its own (docs/problems.md lists which).
struct ProblemConfig {
  ProblemKind name = ProblemKind::shaken_layer;
  Axis direction = Axis::x;  // riemann: the interface's normal; waves: the direction they travel
  double position = 84.0;    // riemann: the interface's coordinate along direction (the default box's middle in x)
  // riemann: the states below and above position. The defaults are Sod's ratios (density 8, pressure
  // 10 in the dilute limit) at a granular density.
  FlowState left{0.1, 0.0, 0.0, 0.0, 1.0};
  FlowState right{0.0125, 0.0, 0.0, 0.0, 0.8};
  FlowState state{0.1, 0.0, 0.0, 0.0, 1.0};  // uniform: the state; waves: the state they travel on
  double amplitude = 1e-3;                   // sound_wave: dp/p; shear_wave: du/c
  int modes = 1;                             // waves: wavelengths in the box along direction
};

struct RunControl {
  double cycles = 10.0;  // plate cycles to run (when drive.g > 0 and Gamma > 0)
  double t_end = 0.0;    // or a time to run to; used when > 0
  long max_steps = 0;    // stop after this many steps; 0 = no limit
};

struct OutputConfig {
  std::string dir = "out/run";  // output folder; never overwritten without --overwrite
  double snapshot_phase = 0.0;  // snapshot every this fraction of a cycle; 0 = none
  double snapshot_from = 0.0;   // ... during cycles [snapshot_from, snapshot_to)
  double snapshot_to = 1e30;
  long snapshot_steps = 0;         // or every N steps; 0 = off
  long history_steps = 100;        // history line every N steps
  double checkpoint_cycles = 1.0;  // checkpoint every this many cycles; 0 = off
  double wall_limit_s = 0.0;       // checkpoint and stop after this wall time; 0 = none
  double progress_s = 5.0;         // progress line every this many seconds
  // BD11 §IV's statistic: the largest value held by at least this fraction of the layer's mass
  // (Ma_max, |dp/dz|_max, |dp/dx|_max; diagnostics/mass_percentile.hpp), 0 <= fraction <= 1.
  double mass_fraction = 0.01;
  long summary_cycles = 6;  // mean and standard deviation over the last N cycles (BD11: 6)
};

// `granhydro sweep` (BD11 §IV): one run per f* = fstar_min, fstar_min + fstar_step, ... <= fstar_max
// at the config's Gamma, each spinup_cycles of spin-up and then measured_cycles measured, with a
// snapshot of the pattern at phase pattern_phase of every measured cycle. `run` ignores it.
struct SweepConfig {
  double fstar_min = 0.2;
  double fstar_max = 0.5;
  double fstar_step = 0.05;
  double spinup_cycles = 250.0;  // BD11: 250 cycles from a flat layer
  long measured_cycles = 6;      // BD11: "data is taken from the next six cycles"
  double pattern_phase = 0.0;    // ft mod 1 of the pattern snapshots
};

struct SimConfig {
  GridConfig grid;
  // The defaults of the constitutive model (physics/granular.hpp has none of its own): e, nu_max,
  // nu_cap, sigma, the Knudsen limiter ell_max = 10 sigma and BD11's Jenkins-Richman transport.
  // `eos-table` tabulates these too.
  GranularParams granular{/*e=*/0.7,        /*nu_max=*/0.65,
                          /*nu_cap=*/0.645, /*sigma=*/1.0,
                          /*ell_max=*/10.0, /*closure=*/TransportClosure::jenkins_richman};
  DriveConfig drive;
  WallConfig walls;
  FloorConfig floors;
  NumericsConfig numerics;
  InitConfig init;
  ProblemConfig problem;
  RunControl run;
  OutputConfig output;
  SweepConfig sweep;
};

}  // namespace granhydro
