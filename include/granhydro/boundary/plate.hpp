#pragma once
// The oscillating plate, seen from the container frame (physics-brief §4, §10): the walls are at
// rest and gravity becomes g_eff(t) = g (1 + Gamma cos 2 pi f t), pointing down. ft = 0 is the
// plate's lowest point (acceleration +Gamma g); the lab-frame plate height is A (1 - cos 2 pi f t).
#include <cmath>

#include "granhydro/config/run_config.hpp"
#include "granhydro/constants.hpp"

namespace granhydro {

// Host only (the driver hands g_eff to the kernels as a number), so the command-line program and
// the config checks use it without Kokkos.
struct Plate {
  double g = 1.0;      // gravity
  double Gamma = 0.0;  // peak acceleration / g
  double f = 0.0;      // frequency, f = f* / sqrt(H/g)
  double A = 0.0;      // amplitude, A = Gamma g / (2 pi f)^2

  static Plate from(const DriveConfig& d) {
    Plate p;
    p.g = d.g;
    p.Gamma = d.Gamma;
    p.f = d.g > 0 ? d.fstar / std::sqrt(d.H / d.g) : 0.0;
    p.A = (p.f > 0 && d.Gamma > 0) ? d.Gamma * d.g / ((2 * kPi * p.f) * (2 * kPi * p.f)) : 0.0;
    return p;
  }
  bool driven() const { return f > 0 && Gamma > 0; }
  double period() const { return f > 0 ? 1.0 / f : 0.0; }
  double cycles(double t) const { return f * t; }
  double g_eff(double t) const { return g * (1.0 + Gamma * std::cos(2 * kPi * f * t)); }
  // The gravity the kernels see at time t: g_eff, or 0 when gravity is off (g = 0, verification).
  double gravity(double t) const { return g > 0 ? g_eff(t) : 0.0; }
  double height(double t) const { return A * (1.0 - std::cos(2 * kPi * f * t)); }
  double velocity(double t) const { return A * 2 * kPi * f * std::sin(2 * kPi * f * t); }
};

}  // namespace granhydro
