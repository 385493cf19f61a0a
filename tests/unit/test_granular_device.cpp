// The constitutive model evaluated inside a parallel_for on the default execution space equals the
// host evaluation: proves the functions are device-callable (and compiled as such under CUDA).
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include "granhydro/compat.hpp"
#include "granhydro/config/run_config.hpp"
#include "granhydro/physics/granular.hpp"

using granhydro::Granular;

namespace {
constexpr int N = 128, K = 9;
using Out = Kokkos::View<double* [K]>;

// A free function: CUDA extended lambdas cannot live inside a gtest TestBody (private member).
void evaluate_on_device(const Granular g, Out out) {
  Kokkos::parallel_for(
      "granular_on_device", Kokkos::RangePolicy<>(0, N), KOKKOS_LAMBDA(const int i) {
        const double nu = 1e-4 + 0.64 * i / (N - 1.0), n = g.number_density(nu), T = 0.05 + 0.01 * i;
        const auto t = g.transport(n, T);
        out(i, 0) = g.g0(nu);
        out(i, 1) = g.chi(nu);
        out(i, 2) = g.dchi_dnu(nu);
        out(i, 3) = g.pressure(n, T);
        out(i, 4) = g.sound_speed(n, T);
        out(i, 5) = t.mu;
        out(i, 6) = t.lambda;
        out(i, 7) = t.kappa;
        out(i, 8) = g.collisional_loss(n, T);
      });
}
}  // namespace

TEST(GranularDevice, KernelValuesMatchHost) {
  const Granular g = granhydro::SimConfig{}.granular;  // the run's model, Knudsen limiter on
  Out out("out", N);
  evaluate_on_device(g, out);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  for (int i = 0; i < N; ++i) {
    const double nu = 1e-4 + 0.64 * i / (N - 1.0), n = g.number_density(nu), T = 0.05 + 0.01 * i;
    const auto t = g.transport(n, T);
    const double ref[K] = {g.g0(nu), g.chi(nu), g.dchi_dnu(nu), g.pressure(n, T),        g.sound_speed(n, T),
                           t.mu,     t.lambda,  t.kappa,        g.collisional_loss(n, T)};
    for (int k = 0; k < K; ++k) EXPECT_NEAR(h(i, k), ref[k], 1e-12 * std::fabs(ref[k])) << i << "," << k;
  }
}
