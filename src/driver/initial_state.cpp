// Initial states: the elastic hydrostatic layer of brief §9.3 (or a uniform gas) with a seeded
// random perturbation of n. The perturbation is a hash of (seed, global cell index), so it is the
// same on every backend and for every thread count.
#include <cmath>
#include <cstdint>

#include "granhydro/driver/simulation.hpp"
#include "granhydro/physics/hydrostatic.hpp"

namespace granhydro {
namespace {

// SplitMix64: a counter-based generator, uniform in [0, 1).
double uniform01(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

void initial_state(const SimConfig& cfg, const Grid& gr,
                   Kokkos::View<double****, Kokkos::LayoutRight, Kokkos::HostSpace> U) {
  const Granular& g = cfg.granular;
  const InitConfig& in = cfg.init;
  const double n_floor = g.number_density(cfg.floors.nu_floor);
  const bool layer = in.profile == InitProfile::hydrostatic;
  const double gravity = cfg.drive.g > 0 ? cfg.drive.g : 1.0;
  const HydrostaticLayer hs = HydrostaticLayer::with_mass(g, in.T0, gravity, kPi * cfg.drive.H / 6.0);
  double mass = 0.0;
  for (int k = 0; k < gr.nz; ++k) {
    const double z = (k + 0.5) * gr.dz;
    const double n_row = layer ? std::fmax(g.number_density(hs.volume_fraction(z)), n_floor)
                               : g.number_density(in.nu0);
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const std::uint64_t id = (std::uint64_t(k) * gr.ny + j) * gr.nx + i;
        const double n = n_row * (1.0 + in.perturbation * (2.0 * uniform01(in.seed, id) - 1.0));
        U(IDN, k + gr.gz, j + gr.gy, i + gr.gx) = n;
        mass += n;
      }
  }
  // The layer holds exactly H particles per unit area (int n dz = H / sigma^3).
  const double scale = layer ? cfg.drive.H * gr.nx * gr.ny / (mass * gr.dz) : 1.0;
  for (int k = 0; k < gr.nz; ++k)
    for (int j = 0; j < gr.ny; ++j)
      for (int i = 0; i < gr.nx; ++i) {
        const int K = k + gr.gz, J = j + gr.gy, I = i + gr.gx;
        const double n = U(IDN, K, J, I) * scale;
        U(IDN, K, J, I) = n;
        U(IMX, K, J, I) = U(IMY, K, J, I) = U(IMZ, K, J, I) = 0.0;
        U(IEN, K, J, I) = 1.5 * n * in.T0;
      }
}

}  // namespace granhydro
