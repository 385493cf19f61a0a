// Checks the output folder of a `granhydro run` of a Riemann problem (problem.name = "riemann"),
// from what the run wrote: its config.toml, snapshots.txt and the last snapshot.
//
//   check_riemann_run DIR exact TOL   L1 error of the density against the exact solution of the
//                                     ideal gas (the dilute elastic limit, gamma = 5/3), < TOL
//   check_riemann_run DIR positive    every snapshot's nu and T finite and > 0
//
// Both first check that the last snapshot is at run.t_end. The L1 error is that of
// tests/verification/test_shocks.cpp: sum |n - n_exact| dx / n_left over a window of half the
// box centred on the interface, averaged over the transverse cells. In a periodic box the box's
// edge is a second interface (the mirror tube); the check refuses to run when the waves of either
// have crossed into the window's other half, so the window holds the exact solution.
// Exit code 0: passed; 1: failed; 2: the run or the arguments do not fit the check.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../verification/exact_riemann.hpp"
#include "granhydro/config/config_file.hpp"
#include "granhydro/io/snapshot.hpp"
#include "granhydro/physics/granular.hpp"

using namespace granhydro;

namespace {

struct Snapshot {
  std::string file;
  double time = 0;
};

std::vector<Snapshot> read_index(const std::string& dir) {
  std::ifstream in(dir + "/snapshots.txt");
  std::vector<Snapshot> out;
  Snapshot s;
  while (in >> s.file >> s.time) out.push_back(s);
  return out;
}

int refuse(const std::string& why) {
  std::fprintf(stderr, "check_riemann_run: %s\n", why.c_str());
  return 2;
}

double component(const FlowState& s, int dir) { return dir == 0 ? s.ux : (dir == 1 ? s.uy : s.uz); }

// The ideal-gas state of a FlowState: density n (M = 1), velocity along dir, p = n T chi.
test::GasState gas(const Granular& g, const FlowState& s, int dir) {
  const double n = g.number_density(s.nu);
  return {n, component(s, dir), n * s.T * g.chi(s.nu)};
}

bool same(const test::GasState& a, const test::GasState& b) { return a.rho == b.rho && a.u == b.u && a.p == b.p; }

int check_exact(const SimConfig& c, const std::string& dir, const Snapshot& last, double tol) {
  const Granular g = c.granular;
  const ProblemConfig& p = c.problem;
  if (c.numerics.transport || (c.numerics.collisional_loss && c.granular.e < 1))
    return refuse("the exact solution is inviscid and elastic: needs numerics.transport = false and no loss");
  const double chi_max = std::fmax(g.chi(p.left.nu), g.chi(p.right.nu));
  if (chi_max - 1 > 1e-5) return refuse("not the dilute limit (chi - 1 = " + std::to_string(chi_max - 1) + ")");
  const int d = static_cast<int>(p.direction);
  const int n[3] = {c.grid.nx, c.grid.ny, c.grid.nz};
  const double L[3] = {c.grid.Lx, c.grid.Ly, c.grid.Lz};
  if (d == 2 && !c.grid.periodic_z) return refuse("the window check assumes a periodic direction");
  const double x0 = p.position, w = 0.5 * std::fmin(x0, L[d] - x0), t = last.time;
  const test::GasState gl = gas(g, p.left, d), gr = gas(g, p.right, d);
  const test::ExactRiemann exact(gl, gr, 5.0 / 3.0), mirror(gr, gl, 5.0 / 3.0);
  // The window is [x0 - w, x0 + w]; the mirror, at x = 0 = L, has the right state below it (x < L)
  // and the left state above it (x > 0).
  if (!same(exact.sample(-w / t), gl) || !same(exact.sample(w / t), gr) || !same(mirror.sample((x0 - w) / t), gl) ||
      !same(mirror.sample(-(L[d] - x0 - w) / t), gr))
    return refuse("waves have crossed the window's edges by t = " + std::to_string(t) + ": shorten run.t_end");
  const std::vector<double> nu = read_snapshot_field(dir + "/" + last.file, "nu");
  const double dx = L[d] / n[d];
  const long transverse = long(n[0]) * n[1] * n[2] / n[d];
  double l1 = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int at[3] = {i, j, k};
        const double x = (at[d] + 0.5) * dx;
        if (std::fabs(x - x0) > w) continue;
        const double rho = nu[(long(k) * n[1] + j) * n[0] + i] / p.left.nu;  // n / n_left
        l1 += std::fabs(rho - exact.sample((x - x0) / t).rho / gl.rho) * dx;
      }
  l1 /= double(transverse);
  std::printf("L1(rho) = %.5g (tolerance %.5g) at t = %.9g, %d cells, dx = %.4g, window [%.4g, %.4g]\n", l1, tol, t,
              n[d], dx, x0 - w, x0 + w);
  return l1 < tol ? 0 : 1;
}

int check_positive(const std::string& dir, const std::vector<Snapshot>& snaps, double nu_left) {
  double nu_min = 1e300, T_min = 1e300;
  for (const Snapshot& s : snaps) {
    const std::vector<double> nu = read_snapshot_field(dir + "/" + s.file, "nu");
    const std::vector<double> T = read_snapshot_field(dir + "/" + s.file, "T");
    for (std::size_t c = 0; c < nu.size(); ++c) {
      if (!(std::isfinite(nu[c]) && nu[c] > 0 && std::isfinite(T[c]) && T[c] > 0)) {
        std::printf("FAIL %s: cell %zu has nu = %g, T = %g\n", s.file.c_str(), c, nu[c], T[c]);
        return 1;
      }
      nu_min = std::fmin(nu_min, nu[c]);
      T_min = std::fmin(T_min, T[c]);
    }
  }
  std::printf("%zu snapshots positive: smallest nu = %.4g (%.4g of the left state), smallest T = %.4g\n", snaps.size(),
              nu_min, nu_min / nu_left, T_min);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 2 ? argv[2] : "";
  if (!((mode == "exact" && argc == 4) || (mode == "positive" && argc == 3)))
    return refuse("usage: check_riemann_run DIR exact TOL | check_riemann_run DIR positive");
  const std::string dir = argv[1];
  try {
    const SimConfig c = parse_config_file(dir + "/config.toml");
    if (c.problem.name != ProblemKind::riemann) return refuse("problem.name is not \"riemann\"");
    const std::vector<Snapshot> snaps = read_index(dir);
    if (snaps.empty()) return refuse("no snapshots listed in " + dir + "/snapshots.txt");
    const Snapshot& last = snaps.back();
    if (std::fabs(last.time - c.run.t_end) > 1e-12 * c.run.t_end) {
      std::printf("FAIL: the last snapshot %s is at t = %.17g, not at run.t_end = %.17g\n", last.file.c_str(),
                  last.time, c.run.t_end);
      return 1;
    }
    if (mode == "exact") return check_exact(c, dir, last, std::stod(argv[3]));
    return check_positive(dir, snaps, c.problem.left.nu);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
}
