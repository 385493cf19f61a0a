#include "granhydro/physics/hydrostatic.hpp"

#include <cmath>

namespace granhydro {

HydrostaticLayer HydrostaticLayer::with_mass(const Granular& g, double T, double gravity, double nu_column) {
  HydrostaticLayer h;
  h.g = g;
  h.T = T;
  h.gravity = gravity;
  // nu_b chi(nu_b) = nu_column g / T: the EOS inversion solves exactly this (p/T -> n).
  const double target = nu_column * gravity / T;
  h.nu_b = g.volume_fraction(g.density_from_pressure(g.number_density(target), 1.0, g.number_density(0.3)));
  return h;
}

double HydrostaticLayer::integral_g0(double nu) const {
  const double a = g.g0_exponent();
  const double x = std::pow(nu / g.nu_max, a);
  double sum = 0.0, xk = 1.0;
  for (int k = 0; k < 100000; ++k) {
    const double term = xk / (a * k + 1.0);
    sum += term;
    if (term < 1e-17 * sum) break;
    xk *= x;
  }
  return nu * sum;
}

double HydrostaticLayer::height(double nu) const {
  return (T / gravity) *
         (std::log(nu_b / nu) +
          2.0 * (1.0 + g.e) * (nu_b * g.g0(nu_b) - nu * g.g0(nu) + integral_g0(nu_b) - integral_g0(nu)));
}

double HydrostaticLayer::volume_fraction(double z) const {
  if (z <= 0.0) return nu_b;
  // z(nu) decreases from 0 at nu_b to +inf at 0: bisect in log nu.
  double lo = std::log(nu_b) - 2.0 * gravity * z / T - 50.0, hi = std::log(nu_b);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (height(std::exp(mid)) > z ? lo : hi) = mid;
    if (hi - lo < 1e-15) break;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace granhydro
