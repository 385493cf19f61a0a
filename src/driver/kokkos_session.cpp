// Kokkos's lifetime for the command-line program (driver/kokkos_session.hpp).
#include "granhydro/driver/kokkos_session.hpp"

#include <stdlib.h>
#include <unistd.h>
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <iostream>

namespace granhydro {
namespace {

// While alive, file descriptor 1 (stdout) is a copy of 2 (stderr): whatever Kokkos prints while
// it initializes or finalizes (e.g. its OMP_PROC_BIND warning, on std::cout) goes to stderr, so
// stdout holds only the program's own output (`granhydro eos-table --csv - > table.csv`).
class StdoutToStderr {
 public:
  StdoutToStderr() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = dup(1);
    if (saved_ >= 0) dup2(2, 1);
  }
  ~StdoutToStderr() {
    std::cout.flush();
    std::fflush(stdout);
    if (saved_ >= 0) {
      dup2(saved_, 1);
      close(saved_);
    }
  }
  StdoutToStderr(const StdoutToStderr&) = delete;
  StdoutToStderr& operator=(const StdoutToStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

KokkosSession::KokkosSession(int& argc, char** argv) {
  StdoutToStderr quiet;
  // A quiet start: Kokkos's start-up warnings (above all its OMP_PROC_BIND advice, printed on every
  // run without the variable) are off unless the user asks for them with KOKKOS_DISABLE_WARNINGS=OFF
  // (or sets it at all: a value already there is kept). The binding advice is in `granhydro
  // --version` and the README instead. Kokkos 3.4 to 5.x read this variable.
  setenv("KOKKOS_DISABLE_WARNINGS", "ON", 0);
  Kokkos::initialize(argc, argv);
}

KokkosSession::~KokkosSession() {
  StdoutToStderr quiet;
  Kokkos::finalize();
}

}  // namespace granhydro
