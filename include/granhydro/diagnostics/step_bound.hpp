#pragma once
// What bound a time step: the smallest of the limits (numerics/timestep), after the growth cap and
// dt_max; `output` when the step was shortened to land on an output time, `retry` when it was
// halved and retaken. Plain data (no Kokkos): the per-cycle statistics and the logs use it.
#include <cstdio>
#include <string>

namespace granhydro {

enum class StepBound : int { acoustic = 0, positivity, viscous, thermal, cooling, growth, dt_max, output, retry };
constexpr int kStepBounds = 9;

inline const char* step_bound_name(StepBound b) {
  constexpr const char* names[kStepBounds] = {"acoustic", "positivity", "viscous", "thermal", "cooling",
                                              "growth",   "dt_max",     "output",  "retry"};
  const int i = int(b);
  return i >= 0 && i < kStepBounds ? names[i] : "?";
}

// Steps, their mean dt and RKL2 stages, and the share each limit bound, as a line for a summary.
struct StepTally {
  double steps = 0, dt_sum = 0, stages = 0;
  double bound[kStepBounds] = {};

  void add(double dt, int sts_stages, StepBound b) {
    steps += 1;
    dt_sum += dt;
    stages += sts_stages;
    if (int(b) >= 0 && int(b) < kStepBounds) bound[int(b)] += 1;
  }
  std::string text() const {
    char buf[160];
    const double n = steps > 0 ? steps : 1.0;
    std::snprintf(buf, sizeof buf, "steps: %.0f, mean dt %.4g, RKL2 stages %.3g per step; dt bound by", steps,
                  dt_sum / n, stages / n);
    std::string s = buf;
    bool any = false;
    for (int b = 0; b < kStepBounds; ++b) {
      if (bound[b] <= 0) continue;
      std::snprintf(buf, sizeof buf, "%s %s %.3g%%", any ? "," : "", step_bound_name(StepBound(b)), 100 * bound[b] / n);
      s += buf;
      any = true;
    }
    return any ? s : s + " -";
  }
};

}  // namespace granhydro
