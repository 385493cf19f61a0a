// The one-launch ghost fill of a one-domain box (boundary/box_ghosts.hpp) against the separate fills
// it replaces (PeriodicHalo's wraps in x, y and z, then the wall mirror over every column), on a
// field of distinct values: every ghost identical, byte for byte, and every interior cell
// untouched. 3D, quasi-2D, a column and a 2D slab in y; walls (no-slip and free-slip, with gravity)
// and a box periodic in z. A fill of a range of the variables: theirs as the whole fill's, the rest
// untouched. And the wall rules both fills and the flux kernels read (WallRules).
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstring>
#include <string>

#include "granhydro/boundary/box_ghosts.hpp"
#include "granhydro/boundary/halo.hpp"
#include "granhydro/boundary/wall_faces.hpp"
#include "granhydro/boundary/wall_mirror.hpp"
#include "granhydro/boundary/walls.hpp"

namespace {
using namespace granhydro;

struct Case {
  const char* name;
  int nx, ny, nz;
  bool periodic_z;
  WallSlip slip;
};

class BoxGhosts : public ::testing::TestWithParam<Case> {};

TEST_P(BoxGhosts, MatchTheSeparateFillsByteForByte) {
  const Case c = GetParam();
  const Grid g = Grid::make(c.nx, c.ny, c.nz, 0.7 * c.nx, 0.9 * c.ny, 1.3 * c.nz);
  Array4 a("a", int(kNPrim), g.NZ(), g.NY(), g.NX()), b("b", int(kNPrim), g.NZ(), g.NY(), g.NX());
  auto h = Kokkos::create_mirror(a);  // a copy even where a is host memory
  // distinct, positive values everywhere (the ghosts too: stale values a fill must overwrite)
  for (int v = 0; v < kNPrim; ++v)
    for (int k = 0; k < g.NZ(); ++k)
      for (int j = 0; j < g.NY(); ++j)
        for (int i = 0; i < g.NX(); ++i) h(v, k, j, i) = 1.0 + std::sin(1.0 + v + 7.1 * k + 3.3 * j + 1.7 * i) * 0.5;
  Kokkos::deep_copy(a, h);
  Kokkos::deep_copy(b, h);
  WallConfig walls;
  walls.slip = c.slip;
  const double g_eff = 1.7;
  fill_box_ghosts(a, g, c.periodic_z, walls, g_eff);
  PeriodicHalo(g, c.periodic_z).exchange(b);
  if (!c.periodic_z) fill_wall_ghosts(b, g, walls, g_eff);
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  long differ = 0, ghosts = 0, touched = 0;
  for (int v = 0; v < kNPrim; ++v)
    for (int k = 0; k < g.NZ(); ++k)
      for (int j = 0; j < g.NY(); ++j)
        for (int i = 0; i < g.NX(); ++i) {
          const bool inside =
              i >= g.gx && i < g.gx + g.nx && j >= g.gy && j < g.gy + g.ny && k >= g.gz && k < g.gz + g.nz;
          if (std::memcmp(&ha(v, k, j, i), &hb(v, k, j, i), sizeof(double)) != 0) ++differ;
          if (inside && std::memcmp(&ha(v, k, j, i), &h(v, k, j, i), sizeof(double)) != 0) ++touched;
          if (!inside && std::memcmp(&ha(v, k, j, i), &h(v, k, j, i), sizeof(double)) != 0) ++ghosts;
        }
  EXPECT_EQ(differ, 0) << "elements that differ from the separate fills";
  EXPECT_EQ(touched, 0) << "interior elements written";
  const long all = long(kNPrim) * g.NX() * g.NY() * g.NZ() - long(kNPrim) * g.nx * g.ny * g.nz;
  EXPECT_GT(ghosts, all / 2) << "the ghosts were not written";  // (a wrapped value may equal the stale one)
}

// A fill of some variables (the RKL2 stages': kParabolicPrims, and ranges that cut the wall rule's
// variables) writes those variables' ghosts as the fill of every variable does, byte for byte, and
// leaves every other element as it was: the one-launch fill and the wall mirror alike.
TEST_P(BoxGhosts, ARangeOfVariablesIsTheWholeFillsOnThemAndLeavesTheRest) {
  const Case c = GetParam();
  const Grid g = Grid::make(c.nx, c.ny, c.nz, 0.7 * c.nx, 0.9 * c.ny, 1.3 * c.nz);
  Array4 all("all", int(kNPrim), g.NZ(), g.NY(), g.NX());
  auto h = Kokkos::create_mirror(all);
  for (int v = 0; v < kNPrim; ++v)
    for (int k = 0; k < g.NZ(); ++k)
      for (int j = 0; j < g.NY(); ++j)
        for (int i = 0; i < g.NX(); ++i) h(v, k, j, i) = 1.0 + std::sin(2.0 + v + 5.1 * k + 3.7 * j + 1.3 * i) * 0.5;
  WallConfig walls;
  walls.slip = c.slip;
  const double g_eff = 1.3;
  Kokkos::deep_copy(all, h);
  fill_box_ghosts(all, g, c.periodic_z, walls, g_eff);
  auto full = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), all);
  for (const PrimRange r : {kParabolicPrims, PrimRange{PN, PVY}, PrimRange{PVZ, PC}, PrimRange{PT, kNPrim}})
    for (const bool box : {true, false}) {
      if (!box && c.periodic_z) continue;  // the wall mirror alone: walled boxes
      Array4 a("a", int(kNPrim), g.NZ(), g.NY(), g.NX()), mirror("mirror", int(kNPrim), g.NZ(), g.NY(), g.NX());
      Kokkos::deep_copy(a, h);
      if (box) {
        fill_box_ghosts(a, g, c.periodic_z, walls, g_eff, r);
      } else {
        fill_wall_ghosts(a, g, walls, g_eff, Box{0, 0, 0, g.NX(), g.NY(), 1}, r);
        Kokkos::deep_copy(mirror, h);
        fill_wall_ghosts(mirror, g, walls, g_eff);  // the reference: the mirror of every variable
      }
      auto ref = box ? full : Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mirror);
      auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
      long wrong = 0, written = 0;
      for (int v = 0; v < kNPrim; ++v)
        for (int k = 0; k < g.NZ(); ++k)
          for (int j = 0; j < g.NY(); ++j)
            for (int i = 0; i < g.NX(); ++i) {
              const bool wall_ghost = k < g.gz || k >= g.gz + g.nz;
              // the range's elements as the reference's (the wall mirror: its ghosts only), the
              // others untouched
              const bool filled = r.has(v) && (box || wall_ghost);
              const double want = filled ? ref(v, k, j, i) : h(v, k, j, i);
              if (std::memcmp(&ha(v, k, j, i), &want, sizeof(double)) != 0) ++wrong;
              if (filled && std::memcmp(&ha(v, k, j, i), &h(v, k, j, i), sizeof(double)) != 0) ++written;
            }
      EXPECT_EQ(wrong, 0) << "variables [" << r.from << ", " << r.to << ")" << (box ? ", box fill" : ", walls");
      if (box || g.gz > 0) {  // (a box one cell high has no wall ghosts)
        EXPECT_GT(written, 0) << "variables [" << r.from << ", " << r.to << ")" << (box ? ", box fill" : ", walls");
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Boxes, BoxGhosts,
                         ::testing::Values(Case{"box3d_walls", 7, 5, 6, false, WallSlip::no_slip},
                                           Case{"box3d_periodic", 7, 5, 6, true, WallSlip::free_slip},
                                           Case{"slice_walls", 9, 1, 6, false, WallSlip::free_slip},
                                           Case{"slice_periodic", 9, 1, 6, true, WallSlip::free_slip},
                                           Case{"column_walls", 1, 1, 8, false, WallSlip::no_slip},
                                           Case{"slab_xy", 6, 5, 1, false, WallSlip::no_slip}),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(WallRules, AreTheWallsSectionsMeaning) {
  WallConfig w;
  EXPECT_EQ(WallRules::of(w, true).tangential_sign, 1.0);  // free-slip (the default): u_t kept
  EXPECT_FALSE(WallRules::of(w, true).sink.on);            // adiabatic (the default)
  EXPECT_FALSE(WallRules::of(w, true).pull);
  w.slip = WallSlip::no_slip;
  w.thermal = WallThermal::inelastic;
  w.e_wall = 0.5;
  w.viscous_pull = true;
  const WallRules r = WallRules::of(w, true);
  EXPECT_EQ(r.tangential_sign, -1.0);  // no-slip: u_t reversed, 0 at the face
  EXPECT_TRUE(r.sink.on);
  EXPECT_DOUBLE_EQ(r.sink.coeff, 0.75 / std::sqrt(2.0 * kPi));
  EXPECT_TRUE(r.pull);
  EXPECT_FALSE(WallRules::of(w, false).sink.on) << "no walls (periodic in z): no sink";
  // the ghosts take their sign from the same rule
  EXPECT_EQ(WallMirror::of(w, Grid::make(4, 1, 8, 4.0, 1.0, 8.0), 1.0).tangential_sign, -1.0);
}

}  // namespace
