// The primitives kernel (chunked and vectorised on host backends) against the pointwise model, on
// rows longer than one chunk with floors, a cell past the cap and the ordinary cells mixed in.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstring>

#include "granhydro/config/run_config.hpp"
#include "granhydro/numerics/primitives.hpp"
#include "granhydro/physics/granular.hpp"

namespace {
using namespace granhydro;

double rel(double a, double b) { return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300); }

void expect_primitives_agree_with_the_model(TransportClosure closure) {
  SimConfig cfg;
  cfg.granular.closure = closure;
  const Granular g = cfg.granular;
  const FloorConfig floors = cfg.floors;
  const Grid grid = Grid::make(150, 3, 2, 150.0, 3.0, 2.0);  // rows of 150: three chunks
  Fields f(grid);
  auto U = Kokkos::create_mirror_view(f.U);
  Kokkos::deep_copy(U, 0.0);
  // state of interior cell (i, j, k): a spread of densities and temperatures
  auto state = [&](int i, int j, int k, double& nu, double& T, double u[3]) {
    nu = 1e-5 + 0.62 * ((i * 7 + j * 3 + k * 11) % 97) / 96.0;
    T = 1e-4 * (1 + (i * 5 + j) % 13);
    u[0] = 0.01 * ((i % 5) - 2);
    u[1] = 0.02 * (j - 1);
    u[2] = -0.005 * k;
  };
  int n_floor_cells = 0, T_floor_cells = 0, cap_cells = 0;
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        double nu, T, u[3];
        state(i, j, k, nu, T, u);
        if (i == 70 && j == 1) {
          nu = 1e-8;
          ++n_floor_cells;
        }  // below the volume-fraction floor
        if (i == 3 && j == 2) {
          T = 1e-12;
          ++T_floor_cells;
        }  // below the temperature floor
        if (i == 140 && j == 0 && k == 1) {
          nu = 0.66;
          ++cap_cells;
        }  // past the cap
        const double n = g.number_density(nu);
        const int I = i + grid.gx, J = j + grid.gy, K = k + grid.gz;
        U(IDN, K, J, I) = n;
        for (int m = 0; m < 3; ++m) U(IMX + m, K, J, I) = n * u[m];
        U(IEN, K, J, I) = 0.5 * n * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) + 1.5 * n * T;
      }
  Kokkos::deep_copy(f.U, U);
  const FloorReport r = compute_primitives(f, g, floors);
  EXPECT_EQ(r.nu_floor_cells, n_floor_cells);
  EXPECT_EQ(r.T_floor_cells, T_floor_cells);
  EXPECT_EQ(r.cap_cells, cap_cells);
  EXPECT_EQ(r.bad_cells, 0.0);
  auto W = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.W);
  auto U1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.U);
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const int I = i + grid.gx, J = j + grid.gy, K = k + grid.gz;
        const double n = U1(IDN, K, J, I);
        const double ux = U1(IMX, K, J, I) / n, uy = U1(IMY, K, J, I) / n, uz = U1(IMZ, K, J, I) / n;
        // at the temperature floor, E - ekin cancels (ekin >> 1.5 n T): the floor is the reference
        const double T = i == 3 && j == 2 ? floors.T_floor
                                          : (U1(IEN, K, J, I) - 0.5 * n * (ux * ux + uy * uy + uz * uz)) / (1.5 * n);
        const Transport t = g.transport(n, T);
        const double ref[kNPrim] = {n,
                                    ux,
                                    uy,
                                    uz,
                                    T,
                                    g.pressure(n, T),
                                    g.sound_speed(n, T),
                                    t.mu,
                                    t.lambda,
                                    t.kappa,
                                    g.collisional_loss(n, T),
                                    t.dufour};
        for (int v = 0; v < kNPrim; ++v) {
          if ((v >= PVX && v <= PVZ) || v == PDUF ? ref[v] == 0.0 : false)
            EXPECT_EQ(W(v, K, J, I), 0.0);
          else
            EXPECT_LT(rel(W(v, K, J, I), ref[v]), 1e-12) << v << " at " << i << " " << j << " " << k;
        }
      }
  // the floored cells hold the floor values
  EXPECT_DOUBLE_EQ(W(PN, grid.gz, 1 + grid.gy, 70 + grid.gx), g.number_density(floors.nu_floor));
  EXPECT_DOUBLE_EQ(W(PT, grid.gz, 2 + grid.gy, 3 + grid.gx), floors.T_floor);
}

// reuse_g0 takes the last pass's pow of g0 where the density is the cached one: a second pass with
// it gives, byte for byte, what a pass without it gives, for cells whose density is unchanged (the
// energy changed), changed, floored before (density, temperature) and floored now.
TEST(Primitives, ReusedPowOfG0IsTheFreshOneByteForByte) {
  SimConfig cfg;
  const Granular g = cfg.granular;
  const FloorConfig floors = cfg.floors;
  const Grid grid = Grid::make(150, 2, 2, 150.0, 2.0, 2.0);
  Fields a(grid), b(grid);
  auto U = Kokkos::create_mirror(a.U);
  Kokkos::deep_copy(U, 0.0);
  auto fill = [&](bool second) {
    for (int k = 0; k < grid.nz; ++k)
      for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
          double nu = 1e-4 + 0.6 * ((i * 7 + j * 3 + k * 11) % 89) / 88.0;
          if (second && i % 3 == 0) nu *= 1.0 + 1e-9;  // changed density
          if (i == 40 && !second) nu = 1e-9;           // floored, then not
          if (i == 41 && second) nu = 1e-9;            // floored now
          double T = (second ? 2e-3 : 1e-3) * (1 + i % 7);
          if (i == 43 && !second) T = 1e-14;  // at the temperature floor, then not, at the same density
          const double n = g.number_density(nu);
          const int I = i + grid.gx, J = j + grid.gy, K = k + grid.gz;
          U(IDN, K, J, I) = n;
          U(IMX, K, J, I) = 0.01 * n;
          U(IMY, K, J, I) = 0.0;
          U(IMZ, K, J, I) = -0.02 * n;
          U(IEN, K, J, I) = 0.5 * n * (1e-4 + 4e-4) + 1.5 * n * T;
        }
  };
  fill(false);
  Kokkos::deep_copy(a.U, U);
  compute_primitives(a, g, floors);
  fill(true);
  Kokkos::deep_copy(a.U, U);
  Kokkos::deep_copy(b.U, U);
  const FloorReport ra = compute_primitives(a, g, floors, true), rb = compute_primitives(b, g, floors);
  EXPECT_EQ(ra.nu_floor_cells, rb.nu_floor_cells);
  EXPECT_GT(ra.nu_floor_cells, 0.0);
  auto Wa = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.W);
  auto Wb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.W);
  long differ = 0;
  for (std::size_t n = 0; n < Wa.size(); ++n)
    if (std::memcmp(Wa.data() + n, Wb.data() + n, sizeof(double)) != 0) ++differ;
  EXPECT_EQ(differ, 0);
}

TEST(Primitives, AgreeWithTheModelCellByCellAndCountTheFloors) {
  expect_primitives_agree_with_the_model(TransportClosure::jenkins_richman);
}
TEST(Primitives, AgreeWithTheGarzoDuftyModelCellByCell) {
  expect_primitives_agree_with_the_model(TransportClosure::garzo_dufty);
}
}  // namespace
