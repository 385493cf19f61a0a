// Runs a small 3D shaken layer (every kernel, walls, periodic halos, floors, RK2) and writes the
// final conserved state as raw doubles, with the time and step count, to argv[1]. Built twice: on
// the default backend (OpenMP, run with 2 threads) and on Kokkos::Serial; the files must be equal
// byte for byte: no reduction that feeds back into the solution depends on the order of summation
// (dt comes from exact Min reductions), so the backends agree bitwise.
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <vector>

#include "granhydro/driver/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.bin\n", argv[0]);
    return 2;
  }
  Kokkos::ScopeGuard guard(argc, argv);
  granhydro::SimConfig c;
  c.grid = granhydro::GridConfig{12, 4, 40, 12.0, 4.0, 20.0, false};
  c.init.perturbation = 0.05;
  c.init.seed = 7;
  granhydro::Simulation sim(c);
  sim.advance_steps(400);
  std::vector<double> u = sim.conserved();
  u.push_back(sim.time());
  u.push_back(double(sim.steps()));
  std::FILE* f = std::fopen(argv[1], "wb");
  if (!f || std::fwrite(u.data(), sizeof(double), u.size(), f) != u.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  std::printf("%s: %s, t = %.6f after %ld steps\n", argv[1], granhydro::ExecSpace::name(), sim.time(), sim.steps());
  return 0;
}
