#pragma once
// Exact Riemann solver for an ideal gas (Toro, ch. 4), for the Sod test in the dilute limit.
#include <cmath>

namespace granhydro::test {

struct GasState {
  double rho, u, p;
};

class ExactRiemann {
 public:
  ExactRiemann(GasState L, GasState R, double gamma) : L_(L), R_(R), g_(gamma) { solve_star(); }
  double p_star() const { return ps_; }
  double u_star() const { return us_; }
  // State at similarity coordinate s = (x - x0)/t.
  GasState sample(double s) const {
    const double g = g_;
    if (s <= us_) {
      const double cL = std::sqrt(g * L_.p / L_.rho);
      if (ps_ > L_.p) {  // left shock
        const double SL = L_.u - cL * std::sqrt((g + 1) / (2 * g) * ps_ / L_.p + (g - 1) / (2 * g));
        if (s <= SL) return L_;
        const double r = L_.rho * ((ps_ / L_.p + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ps_ / L_.p + 1));
        return {r, us_, ps_};
      }
      const double cs = cL * std::pow(ps_ / L_.p, (g - 1) / (2 * g));
      if (s <= L_.u - cL) return L_;
      if (s >= us_ - cs) return {L_.rho * std::pow(ps_ / L_.p, 1 / g), us_, ps_};
      const double f = 2 / (g + 1) + (g - 1) / ((g + 1) * cL) * (L_.u - s);
      return {L_.rho * std::pow(f, 2 / (g - 1)), 2 / (g + 1) * (cL + (g - 1) / 2 * L_.u + s),
              L_.p * std::pow(f, 2 * g / (g - 1))};
    }
    const double cR = std::sqrt(g * R_.p / R_.rho);
    if (ps_ > R_.p) {  // right shock
      const double SR = R_.u + cR * std::sqrt((g + 1) / (2 * g) * ps_ / R_.p + (g - 1) / (2 * g));
      if (s >= SR) return R_;
      const double r = R_.rho * ((ps_ / R_.p + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ps_ / R_.p + 1));
      return {r, us_, ps_};
    }
    const double cs = cR * std::pow(ps_ / R_.p, (g - 1) / (2 * g));
    if (s >= R_.u + cR) return R_;
    if (s <= us_ + cs) return {R_.rho * std::pow(ps_ / R_.p, 1 / g), us_, ps_};
    const double f = 2 / (g + 1) - (g - 1) / ((g + 1) * cR) * (R_.u - s);
    return {R_.rho * std::pow(f, 2 / (g - 1)), 2 / (g + 1) * (-cR + (g - 1) / 2 * R_.u + s),
            R_.p * std::pow(f, 2 * g / (g - 1))};
  }

 private:
  double f_side(double p, const GasState& K, double& df) const {
    const double g = g_, c = std::sqrt(g * K.p / K.rho);
    if (p > K.p) {
      const double A = 2 / ((g + 1) * K.rho), B = (g - 1) / (g + 1) * K.p, q = std::sqrt(A / (p + B));
      df = q * (1 - (p - K.p) / (2 * (B + p)));
      return (p - K.p) * q;
    }
    df = 1 / (K.rho * c) * std::pow(p / K.p, -(g + 1) / (2 * g));
    return 2 * c / (g - 1) * (std::pow(p / K.p, (g - 1) / (2 * g)) - 1);
  }
  void solve_star() {
    double p = 0.5 * (L_.p + R_.p);
    for (int it = 0; it < 100; ++it) {
      double dL, dR;
      const double f = f_side(p, L_, dL) + f_side(p, R_, dR) + (R_.u - L_.u);
      const double next = std::fmax(p - f / (dL + dR), 1e-12 * p);
      if (std::fabs(next - p) < 1e-15 * p) {
        p = next;
        break;
      }
      p = next;
    }
    ps_ = p;
    double dL, dR;
    us_ = 0.5 * (L_.u + R_.u) + 0.5 * (f_side(p, R_, dR) - f_side(p, L_, dL));
  }
  GasState L_, R_;
  double g_;
  double ps_ = 0, us_ = 0;
};

}  // namespace granhydro::test
