// Column mass, its Fourier modes and the correlations of the pattern between cycles.
#include "granhydro/analysis/column_pattern.hpp"

#include <cmath>
#include <limits>

namespace granhydro {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<double> column_mass_profile(const std::vector<double>& nu, int nx, int ny, int nz, double dz,
                                        double sigma) {
  std::vector<double> m(size_t(nx), 0.0);
  const double per_nu = 6.0 / (kPi * sigma * sigma * sigma) * dz / double(ny);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m[size_t(i)] += nu[(size_t(k) * size_t(ny) + size_t(j)) * size_t(nx) + size_t(i)];
  for (double& v : m) v *= per_nu;
  return m;
}

// A direct DFT: the sweep transforms a few profiles of at most a few thousand cells per
// frequency, so O(nx^2) costs nothing and needs no FFT library.
std::vector<std::complex<double>> mode_coefficients(const std::vector<double>& m) {
  const size_t n = m.size();
  std::vector<std::complex<double>> c(n / 2 + 1);
  for (size_t k = 0; k < c.size(); ++k) {
    std::complex<double> s = 0.0;
    for (size_t i = 0; i < n; ++i) {
      // the angle reduced exactly in integers first, so large k*i keeps its precision
      const double a = -2.0 * kPi * double((k * i) % n) / double(n);
      s += m[i] * std::complex<double>(std::cos(a), std::sin(a));
    }
    s /= double(n);
    if (k > 0 && 2 * k < n) s *= 2.0;
    c[k] = s;
  }
  return c;
}

int stripe_count(const std::vector<double>& m) {
  const auto c = mode_coefficients(m);
  int best = 0;
  double amp = -1.0;
  for (size_t k = 1; k < c.size(); ++k)
    if (std::abs(c[k]) > amp) {
      amp = std::abs(c[k]);
      best = int(k);
    }
  return best;
}

double lambda_star(double Lx, double H, int count) {
  return count <= 0 ? std::numeric_limits<double>::infinity() : Lx / (double(count) * H);
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n == 0 || b.size() != n) return std::numeric_limits<double>::quiet_NaN();
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= double(n);
  mb /= double(n);
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < n; ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  const double norm = std::sqrt(aa * bb);
  return norm > 0 ? ab / norm : std::numeric_limits<double>::quiet_NaN();
}

double mode_correlation(const std::vector<double>& a, const std::vector<double>& b, int k) {
  const auto ca = mode_coefficients(a), cb = mode_coefficients(b);
  if (k < 1 || size_t(k) >= ca.size() || cb.size() != ca.size()) return std::numeric_limits<double>::quiet_NaN();
  const std::complex<double> x = ca[size_t(k)], y = cb[size_t(k)];
  const double norm = std::abs(x) * std::abs(y);
  return norm > 0 ? std::real(x * std::conj(y)) / norm : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace granhydro
