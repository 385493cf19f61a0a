#pragma once
// Mathematical constants, for host and device code alike (no Kokkos here: host-only files use them).

namespace granhydro {

constexpr double kPi = 3.14159265358979323846;

}  // namespace granhydro
