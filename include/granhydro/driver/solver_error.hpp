#pragma once
// The driver's error type, without Kokkos, so the command-line program can catch it.
#include <stdexcept>

namespace granhydro {

// A run that cannot go on: NaN or negative state, dt below its floor. what() says where and why.
// The program exits with code 3.
struct SolverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granhydro
