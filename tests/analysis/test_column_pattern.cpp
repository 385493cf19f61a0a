// The sweep's pattern measures (analysis/column_pattern.hpp) on synthetic fields with closed
// forms: column mass of a known nu, stripe count of noisy stripes with 1-10 wavelengths, lambda*,
// and the subharmonic correlations of alternating patterns.
#include "granhydro/analysis/column_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granhydro;

namespace {
constexpr double kPi = 3.14159265358979323846;

// m(x) = H (1 + a cos(2 pi k x/Lx + phase)) + noise, on nx cells.
std::vector<double> stripes(int nx, int k, double H, double a, double phase, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<double> m(static_cast<size_t>(nx));
  for (int i = 0; i < nx; ++i) m[size_t(i)] = H * (1 + a * std::cos(2 * kPi * k * (i + 0.5) / nx + phase)) + n(rng);
  return m;
}
}  // namespace

TEST(ColumnPattern, ColumnMassIsTheParticlesPerAreaAveragedOverY) {
  // nu = 0.3 in the lowest 4 of 10 cells of dz = 0.5, at x = 0; 0.15 there at x = 1 in one of the
  // two y rows only: m = 6 nu/pi * 4 * 0.5 (times 1/2 for the half-filled column).
  const int nx = 2, ny = 2, nz = 10;
  std::vector<double> nu(size_t(nx * ny * nz), 0.0);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < ny; ++j) {
      nu[size_t((k * ny + j) * nx + 0)] = 0.3;
      if (j == 0) nu[size_t((k * ny + j) * nx + 1)] = 0.15;
    }
  const auto m = column_mass_profile(nu, nx, ny, nz, 0.5);
  EXPECT_NEAR(m[0], 6 * 0.3 / kPi * 2.0, 1e-14);
  EXPECT_NEAR(m[1], 6 * 0.15 / kPi * 2.0 / 2, 1e-14);
  // sigma = 2: eight times fewer particles
  EXPECT_NEAR(column_mass_profile(nu, nx, ny, nz, 0.5, 2.0)[0], m[0] / 8, 1e-14);
}

TEST(ColumnPattern, ModeCoefficientsAreTheCosineAmplitudes) {
  const auto c = mode_coefficients(stripes(168, 4, 5.4, 0.2, 0.7, 0.0, 1));
  EXPECT_NEAR(c[0].real(), 5.4, 1e-12);
  EXPECT_NEAR(std::abs(c[4]) / 5.4, 0.2, 1e-12);
  for (size_t k = 1; k < c.size(); ++k) {
    if (k != 4) {
      EXPECT_LT(std::abs(c[k]), 1e-12) << k;
    }
  }
}

TEST(ColumnPattern, StripeCountOfNoisyStripesOneToTen) {
  for (int k = 1; k <= 10; ++k)
    for (unsigned seed = 1; seed <= 5; ++seed) {
      // noise with the pattern's own amplitude per cell: the mode still stands out in the spectrum
      const auto m = stripes(168, k, 5.4, 0.05, 0.3 * seed, 0.05 * 5.4, seed);
      EXPECT_EQ(stripe_count(m), k) << "k " << k << ", seed " << seed;
    }
  EXPECT_EQ(stripe_count({1.0}), 0);
  EXPECT_DOUBLE_EQ(lambda_star(168, 5.4, 4), 168 / (4 * 5.4));
  EXPECT_TRUE(std::isinf(lambda_star(168, 5.4, 0)));
}

TEST(ColumnPattern, SubharmonicCorrelationOfAlternatingPatterns) {
  // peaked stripes (a mode and its second harmonic) whose peaks become valleys after one cycle:
  // the dominant mode is exactly antiphased, the whole profile less (its even harmonic stays)
  const int nx = 120, k = 3;
  std::vector<double> a(nx), b(nx);
  for (int i = 0; i < nx; ++i) {
    const double x = 2 * kPi * k * (i + 0.5) / nx;
    a[size_t(i)] = 5 + std::cos(x) + 0.5 * std::cos(2 * x);
    b[size_t(i)] = 5 - std::cos(x) + 0.5 * std::cos(2 * x);  // shifted by half a wavelength
  }
  EXPECT_NEAR(mode_correlation(a, b, k), -1.0, 1e-12);
  EXPECT_NEAR(mode_correlation(a, a, k), 1.0, 1e-12);
  // Pearson of the whole: (P_even - P_odd)/(P_even + P_odd) = (0.25 - 1)/(0.25 + 1)
  EXPECT_NEAR(pearson(a, b), -0.6, 1e-12);
  EXPECT_NEAR(pearson(a, a), 1.0, 1e-12);
  // noise only: near 0; a constant profile: NaN
  const auto n1 = stripes(4096, 1, 1.0, 0.0, 0.0, 1.0, 7), n2 = stripes(4096, 1, 1.0, 0.0, 0.0, 1.0, 8);
  EXPECT_LT(std::fabs(pearson(n1, n2)), 0.06);
  EXPECT_TRUE(std::isnan(pearson(std::vector<double>(8, 2.0), a)));
  EXPECT_TRUE(std::isnan(mode_correlation(a, b, 0)));
}
