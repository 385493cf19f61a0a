#pragma once
// SIGINT and SIGTERM turned into a stop request for the campaign (checkpoint, then stop), for as
// long as the object lives; the previous handlers are restored after. Shared by run and sweep.
#include <csignal>

namespace granhydro {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // Non-zero (the signal's number) once one arrived; polled by the campaign after every step.
  const volatile std::sig_atomic_t* request() const;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace granhydro
