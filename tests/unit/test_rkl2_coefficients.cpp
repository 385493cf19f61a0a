// The RKL2 scheme's coefficients (numerics/super_time_step.hpp), on the scalar test equation
// y' = lambda y: stable over its whole reach, second order, and the bookkeeping recurrences.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "granhydro/numerics/super_time_step.hpp"

using namespace granhydro;

namespace {

// Y_s of one s-stage step of y' = lambda y, y(0) = 1, over tau, with z = lambda tau.
double rkl2_scalar(int s, double z) {
  std::vector<double> Y(s + 1);
  Y[0] = 1.0;
  const double M0 = z * Y[0];  // tau M(Y_0)
  Y[1] = Y[0] + rkl2_coefficients(s, 1).mu_tilde * M0;
  for (int j = 2; j <= s; ++j) {
    const Rkl2Coefficients c = rkl2_coefficients(s, j);
    Y[j] =
        c.mu * Y[j - 1] + c.nu * Y[j - 2] + (1 - c.mu - c.nu) * Y[0] + c.mu_tilde * z * Y[j - 1] + c.gamma_tilde * M0;
  }
  return Y[s];
}

}  // namespace

TEST(Rkl2Coefficients, StageCountCoversTheRatioAndNoFewerWould) {
  for (const double r : {0.0, 0.5, 1.0, 1.01, 3.7, 10.0, 57.3, 1000.0}) {
    const int s = rkl2_stages(r);
    EXPECT_GE(s, 2);
    EXPECT_GE(rkl2_reach(s), r);
    if (s > 2) {
      EXPECT_LT(rkl2_reach(s - 1), r) << r;
    }
  }
  EXPECT_EQ(rkl2_reach(2), 1.0);
}

TEST(Rkl2Coefficients, StableOverTheWholeReach) {
  // forward Euler is stable for -2 <= z <= 0; s stages reach (s^2 + s - 2)/4 times further
  for (int s = 2; s <= 40; ++s) {
    const double zmin = -2.0 * rkl2_reach(s);
    for (int m = 0; m <= 2000; ++m) {
      const double z = zmin * m / 2000.0;
      ASSERT_LE(std::fabs(rkl2_scalar(s, z)), 1.0 + 1e-12) << "s " << s << " z " << z;
    }
  }
}

TEST(Rkl2Coefficients, SecondOrderAccurate) {
  for (int s : {2, 3, 7, 20}) {
    const double e1 = std::fabs(rkl2_scalar(s, -1e-2) - std::exp(-1e-2));
    const double e2 = std::fabs(rkl2_scalar(s, -5e-3) - std::exp(-5e-3));
    EXPECT_NEAR(std::log2(e1 / e2), 3.0, 0.1) << s;  // local error O(z^3)
  }
}

TEST(Rkl2Coefficients, SurvivalIsTheResponseOfYsToAChangeOfYj) {
  // with the operator off (z = 0), a change d of Y_j reaches Y_s as survival(s, j) d
  for (int s : {2, 5, 12}) {
    for (int j = 0; j <= s; ++j) {
      std::vector<double> Y(s + 1, 0.0);
      Y[j] = 1.0;  // everything else 0: the response to a unit change of Y_j
      for (int k = std::max(j + 1, 1); k <= s; ++k) {
        const Rkl2Coefficients c = rkl2_coefficients(s, k);
        Y[k] = k == 1 ? Y[0] : c.mu * Y[k - 1] + c.nu * Y[k - 2] + (1 - c.mu - c.nu) * Y[0];
      }
      EXPECT_NEAR(rkl2_survival(s, j), Y[s], 1e-14) << s << " " << j;
    }
  }
}

TEST(Rkl2Coefficients, CombinationIsTheLinearShareOfEachEvaluation) {
  // For M(Y) = w constant, Y_s = Y_0 + tau w (first-order exactness): the combination is w.
  for (int s : {2, 6, 31}) {
    Rkl2Combination c(s);
    for (int j = 1; j <= s; ++j) c.add(j, 2.5);
    EXPECT_NEAR(c.value(), 2.5, 1e-13) << s;
  }
}
