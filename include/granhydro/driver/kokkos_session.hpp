#pragma once
// Kokkos initialised for the life of the object, behind a header without Kokkos, so that the
// command-line program (src/app/, host compiler only) can hold it. Whatever Kokkos prints while it
// starts or stops goes to stderr: stdout holds only the program's own output.

namespace granhydro {

class KokkosSession {
 public:
  KokkosSession(int& argc, char** argv);
  ~KokkosSession();
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;
};

}  // namespace granhydro
