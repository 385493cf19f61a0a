#pragma once
// Wall time per kernel group, for the end-of-run table. Each scope fences, so the time is the
// kernel's own; the fences cost little next to the kernels at the sizes granhydro runs.
#include <chrono>
#include <map>
#include <string>

#include <Kokkos_Core.hpp>

namespace granhydro {

class KernelTimes {
 public:
  class Scope {
   public:
    Scope(KernelTimes& t, const char* name) : t_(t), name_(name), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      if (t_.fence_) Kokkos::fence();
      t_.seconds_[name_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    KernelTimes& t_;
    const char* name_;
    std::chrono::steady_clock::time_point start_;
  };
  // Scopes that do not fence while it lives: kernels that must keep running on a GPU while the
  // host waits for halo messages (Simulation::each_face_box). Their time is then counted where the
  // host next waits; on host backends a kernel has finished when its launch returns, so nothing
  // moves.
  class Unfenced {
   public:
    explicit Unfenced(KernelTimes& t) : t_(t), was_(t.fence_) { t_.fence_ = false; }
    ~Unfenced() { t_.fence_ = was_; }
    Unfenced(const Unfenced&) = delete;
    Unfenced& operator=(const Unfenced&) = delete;

   private:
    KernelTimes& t_;
    bool was_;
  };
  const std::map<std::string, double>& seconds() const { return seconds_; }
  void clear() { seconds_.clear(); }

 private:
  std::map<std::string, double> seconds_;
  bool fence_ = true;
};

}  // namespace granhydro
