#pragma once
// Shared set-ups for the verification tests.
#include <cmath>
#include <vector>

#include "granhydro/driver/simulation.hpp"
#include "granhydro/io/config_file.hpp"

// The repository's configs/ folder (set by tests/CMakeLists.txt).
#ifndef GRANHYDRO_CONFIGS
#define GRANHYDRO_CONFIGS "configs"
#endif

namespace granhydro::test {

// A config of configs/verification/, through the same parser users go through.
inline SimConfig verification_config(const char* name) {
  return parse_config_file(std::string(GRANHYDRO_CONFIGS) + "/verification/" + name);
}

// A quiet base: no gravity, no drive, periodic in z, elastic, limiter and floors well out of the way.
inline SimConfig periodic_box(int nx, int ny, int nz, double Lx, double Ly, double Lz) {
  SimConfig c;
  c.grid = GridConfig{nx, ny, nz, Lx, Ly, Lz, true};
  c.granular.e = 1.0;
  c.granular.ell_max = 0.0;
  c.drive.g = 0.0;
  c.drive.Gamma = 0.0;
  c.floors.nu_floor = 1e-14;
  c.floors.T_floor = 1e-14;
  c.init.profile = InitProfile::uniform;
  c.init.perturbation = 0.0;
  return c;
}

// Amplitude of sin(k x) (and cos) of an x-profile sampled at cell centres.
inline double fourier_amplitude(const std::vector<double>& f, double dx, double k, double mean, bool cosine) {
  double s = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    const double x = (i + 0.5) * dx;
    s += (f[i] - mean) * (cosine ? std::cos(k * x) : std::sin(k * x));
  }
  return 2.0 * s / f.size();
}

}  // namespace granhydro::test
