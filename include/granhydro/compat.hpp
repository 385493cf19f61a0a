#pragma once
// The few spellings that differ between Kokkos 3.4 and 5.x, in one place (docs/portability.md).
// Everything else in granhydro uses the spelling common to both.
#include <Kokkos_Core.hpp>

#include "granhydro/constants.hpp"  // kPi (Kokkos::numbers::pi is 5.x only)

// Kokkos 3.4 defines only KOKKOS_VERSION (MMmmpp); KOKKOS_VERSION_MAJOR would read as 0 in #if.
#define GRANHYDRO_KOKKOS_MAJOR (KOKKOS_VERSION / 10000)

namespace granhydro {

// Math functions: Kokkos::Experimental:: in 3.x, Kokkos:: from 4.0 on; each rejects the other.
#if KOKKOS_VERSION >= 40000
namespace kmath = ::Kokkos;
#else
namespace kmath = ::Kokkos::Experimental;
#endif

// min/max/abs are missing from 3.4's math namespace; these work on every version and on device.
KOKKOS_INLINE_FUNCTION double dmin(double a, double b) { return a < b ? a : b; }
KOKKOS_INLINE_FUNCTION double dmax(double a, double b) { return a > b ? a : b; }
KOKKOS_INLINE_FUNCTION double dabs(double a) { return a < 0 ? -a : a; }

// The execution space of every granhydro kernel. GRANHYDRO_FORCE_SERIAL builds the same kernels
// on Kokkos::Serial (the serial-vs-OpenMP regression test links such a second copy of the core).
#if defined(GRANHYDRO_FORCE_SERIAL)
using ExecSpace = Kokkos::Serial;
#else
using ExecSpace = Kokkos::DefaultExecutionSpace;
#endif
using Policy = Kokkos::RangePolicy<ExecSpace>;
// R indices, the last the fastest on every backend (so that neighbouring threads, or a host's inner
// loop, walk contiguous memory), none decoded from a flat index: for the launches that walk ghost
// layers or message buffers rather than a box (boundary/).
template <int R>
using IndexPolicy = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<R, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;

// Fully unroll the short loop that follows (over velocity components or conserved variables), so
// that the loop around a kernel's body is the one the compiler vectorises: gcc otherwise
// vectorises the 3- or 5-trip inner loop and gives up on the row. nvcc's host pass defines
// __GNUC__ but rejects the GCC pragma (warning 1675-D): nothing there.
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__) || defined(__clang__)
#define GRANHYDRO_UNROLL _Pragma("unroll")
#elif defined(__GNUC__) && !defined(__NVCC__)
#define GRANHYDRO_UNROLL _Pragma("GCC unroll 8")
#else
#define GRANHYDRO_UNROLL
#endif

// The iterations of the loop that follows are independent (each writes only its own cells): lets
// gcc vectorise a row whose stores it cannot tell apart from its loads.
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDA_ARCH__) && !defined(__NVCC__)
#define GRANHYDRO_IVDEP _Pragma("GCC ivdep")
#else
#define GRANHYDRO_IVDEP
#endif

// HostMirror was removed in 5.2; host_mirror_type exists in both.
template <class View>
using HostMirror = typename View::host_mirror_type;

}  // namespace granhydro
