#pragma once
// The field arrays. One 4D view per state, U(var, k, j, i), with LayoutRight pinned so that i is
// the fastest index on every backend (AthenaK/Idefix style); named variable indices.
#include <string>

#include "granhydro/compat.hpp"
#include "granhydro/mesh/grid.hpp"

namespace granhydro {

using Array4 = Kokkos::View<double****, Kokkos::LayoutRight, ExecSpace::memory_space>;

// Conserved variables: number (= mass, M = 1) density, momentum, total energy E = n|u|^2/2 + 3nT/2.
enum Cons : int { IDN = 0, IMX = 1, IMY = 2, IMZ = 3, IEN = 4, kNCons = 5 };
// Primitive and derived variables, computed by the primitives kernel for every cell and ghost.
// PGAM is the collisional loss rate gamma (per volume), kept so the update and dt kernels need
// no second evaluation of g0 (a pow) per cell. PDUF is the heat flux per density gradient
// (Garzo-Dufty's mu; 0 under Jenkins-Richman): q = -kappa grad T - dufour grad n. Within an RKL2
// half step it keeps its value from the half step's start (numerics/super_time_step.hpp).
enum Prim : int {
  PN = 0,
  PVX = 1,
  PVY = 2,
  PVZ = 3,
  PT = 4,
  PP = 5,
  PC = 6,
  PMU = 7,
  PLAM = 8,
  PKAP = 9,
  PGAM = 10,
  PDUF = 11,
  kNPrim = 12
};

// A contiguous range [from, to) of W's variables: what a ghost fill copies.
struct PrimRange {
  int from = 0, to = kNPrim;
  KOKKOS_INLINE_FUNCTION bool has(int v) const { return v >= from && v < to; }
};
// Within an RKL2 half step n is fixed, dufour frozen, and gamma read by no kernel through a ghost:
// the stages' fills need only u, T, p, c and the three transport coefficients (PVX ... PKAP).
constexpr PrimRange kParabolicPrims{PVX, PGAM};
static_assert(PVX == 1 && PKAP + 1 == PGAM && PGAM + 1 == PDUF && PDUF + 1 == kNPrim, "kParabolicPrims' range");

struct Fields {
  Grid grid;
  Array4 U;     // conserved state, the one the time integrator advances
  Array4 U0;    // copy at the start of a step (RK stages)
  Array4 W;     // primitives of U, ghosts filled by the boundary conditions
  Array4 F[3];  // face fluxes in x, y, z (only active directions are allocated)
  Array4 flag;  // (1, k, j, i): the positivity-fallback round a cell was flagged in, 0 = none
  // Super-time-stepping (allocated only with it; numerics/super_time_step.hpp): the state at the
  // start of the step (where a retaken step restarts), the stage before last Y_{j-2}, and the
  // parabolic operator of the sub-step's initial state M(Y_0). Y_0 itself is U0. W_next: where a
  // fused stage writes W(Y_j) while its neighbours still read W(Y_{j-1}) in W; the two then swap.
  Array4 U_step, Y_prev, M0, W_next;
  // (2, k, j, i): the density of the last primitives pass and the one pow of its g0 (x in
  // physics/granular.hpp's g0_power; key -1 where the cell took the cell-by-cell path: bad, past the
  // cap or at the temperature floor; a cell lifted to the density floor keys that). A pass whose
  // density is unchanged (the end of a split step: n is fixed through the parabolic and cooling
  // sub-steps) takes x from here instead of calling pow again; the same argument gives the same x.
  Array4 eos_cache;

  // Bytes the constructor allocates: every View below, ghosts included. The memory check before a
  // run (driver/memory.hpp) uses it, so a View added here must be counted here. In double: exact
  // to 2^53 bytes and never overflows, whatever the extents.
  static double bytes(const Grid& g, bool super_time_stepping = false, bool fused_stage = false) {
    const double cells = double(g.NX()) * double(g.NY()) * double(g.NZ());
    const int sts = super_time_stepping ? 3 * int(kNCons) + (fused_stage ? int(kNPrim) : 0) : 0;
    return double(sizeof(double)) * cells *
           double(2 * int(kNCons) + int(kNPrim) + 1 + 2 + int(kNCons) * g.active_dims() + sts);
  }

  // fused_stage: the fused RKL2 stage's W_next too (numerics/super_time_step.hpp, uses_fused_stage).
  explicit Fields(const Grid& g, bool super_time_stepping = false, bool fused_stage = false) : grid(g) {
    const int NX = g.NX(), NY = g.NY(), NZ = g.NZ();
    U = Array4("U", int(kNCons), NZ, NY, NX);
    U0 = Array4("U0", int(kNCons), NZ, NY, NX);
    W = Array4("W", int(kNPrim), NZ, NY, NX);
    flag = Array4("fallback_flag", 1, NZ, NY, NX);
    eos_cache = Array4("eos_cache", 2, NZ, NY, NX);
    const char* names[3] = {"Fx", "Fy", "Fz"};
    for (int d = 0; d < 3; ++d)
      if (g.active(d)) F[d] = Array4(std::string(names[d]), int(kNCons), NZ, NY, NX);
    if (super_time_stepping) {
      U_step = Array4("U_step", int(kNCons), NZ, NY, NX);
      Y_prev = Array4("Y_prev", int(kNCons), NZ, NY, NX);
      M0 = Array4("M0", int(kNCons), NZ, NY, NX);
      if (fused_stage) W_next = Array4("W_next", int(kNPrim), NZ, NY, NX);
    }
  }
};

}  // namespace granhydro
