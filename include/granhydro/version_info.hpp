#pragma once
// Version, git commit, Kokkos version and enabled backends, for --version and every output file.
#include <string>

namespace granhydro {
std::string version_string();   // one line: "granhydro 0.1.0 (commit abc) Kokkos 3.4.1 [OpenMP, Serial]"
std::string kokkos_version();   // "3.4.1"
std::string kokkos_backends();  // "OpenMP, Serial"
}  // namespace granhydro
