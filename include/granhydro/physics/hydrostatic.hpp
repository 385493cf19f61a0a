#pragma once
// The isothermal hydrostatic layer of physics-brief §9.3 (exact for e = 1, the initial state of
// every run): T d(n chi)/dz = -n g integrates to
//   z(nu) = (T/g) { ln(nu_b/nu) + 2(1+e) [nu_b g0(nu_b) - nu g0(nu) + I(nu_b) - I(nu)] },
// I(nu) = int_0^nu g0 = nu sum_k (nu/nu_max)^{ak} / (ak + 1), with plate value nu_b fixed by the
// mass per area: int nu dz = nu_b chi(nu_b) T / g. Host-side only.
#include "granhydro/physics/granular.hpp"

namespace granhydro {

struct HydrostaticLayer {
  Granular g;
  double T = 1.0;        // temperature
  double gravity = 1.0;  // g
  double nu_b = 0.0;     // volume fraction at the plate

  // The layer holding `nu_column` = int nu dz (= pi H / 6 for depth H) at temperature T.
  static HydrostaticLayer with_mass(const Granular& g, double T, double gravity, double nu_column);

  double integral_g0(double nu) const;     // I(nu)
  double height(double nu) const;          // z(nu), 0 at nu = nu_b
  double volume_fraction(double z) const;  // nu(z), z >= 0, by bisection on height()
};

}  // namespace granhydro
