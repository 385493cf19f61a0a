cmake_minimum_required(VERSION 3.16)
project(granhydro VERSION 0.2.0 LANGUAGES C CXX)

# C++17 by default; the code also builds as C++20 (Kokkos 5 requires it: -DCMAKE_CXX_STANDARD=20).
if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRANHYDRO_TESTS "Build the GoogleTest suite" ON)
option(GRANHYDRO_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(GRANHYDRO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# MPI domain decomposition in x and y (docs/parallel.md): Debian's OpenMPI (libopenmpi-dev). Off,
# the program is the serial one and no MPI is needed.
option(GRANHYDRO_MPI "Build with MPI (mpirun -n N granhydro run ...)" OFF)
set(GRANHYDRO_KOKKOS_FLAVOUR "openmp" CACHE STRING
    "Which Kokkos of scripts/setup-deps.sh to use when no Kokkos_ROOT is given (openmp|debug)")

# A user's Kokkos (-DKokkos_ROOT=... or Kokkos_DIR) always wins; otherwise the one that
# scripts/setup-deps.sh built into the cache outside the tree.
if(NOT DEFINED Kokkos_ROOT AND NOT DEFINED ENV{Kokkos_ROOT} AND NOT DEFINED Kokkos_DIR)
  if(DEFINED ENV{GRANHYDRO_CACHE})
    set(_cache "$ENV{GRANHYDRO_CACHE}")
  elseif(DEFINED ENV{XDG_CACHE_HOME})
    set(_cache "$ENV{XDG_CACHE_HOME}/granhydro")
  else()
    set(_cache "$ENV{HOME}/.cache/granhydro")
  endif()
  set(Kokkos_ROOT "${_cache}/kokkos-3.4.01-${GRANHYDRO_KOKKOS_FLAVOUR}")
endif()
find_package(Kokkos 3.4 REQUIRED)
message(STATUS "granhydro: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, devices: ${Kokkos_DEVICES}")

# ccache when present (scripts/setup-deps.sh installs it): repeat CI builds compile nothing twice.
# Not under Kokkos's compile launcher (a CUDA Kokkos with the host compiler as CMAKE_CXX_COMPILER,
# the cuda preset): the launcher hands a command to nvcc_wrapper only when its executable is the
# C++ compiler, so `ccache g++ ...` would reach g++ with nvcc's flags (-arch=sm_90, -extended-lambda).
get_property(_kokkos_launcher GLOBAL PROPERTY RULE_LAUNCH_COMPILE)
if(_kokkos_launcher)
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    message(FATAL_ERROR "CMAKE_CXX_COMPILER_LAUNCHER (${CMAKE_CXX_COMPILER_LAUNCHER}) hides the C++ compiler "
            "from Kokkos's compile launcher, which would then give nvcc's flags to ${CMAKE_CXX_COMPILER}: "
            "drop it (docs/portability.md)")
  endif()
  message(STATUS "granhydro: Kokkos's compile launcher is on (${_kokkos_launcher}): no ccache")
else()
  find_program(GRANHYDRO_CCACHE ccache)
  if(GRANHYDRO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${GRANHYDRO_CCACHE})
  endif()
endif()

# Native code generation. -march=native lets the compiler use every instruction of the CPU that
# builds (AVX2/AVX-512, FMA): measured faster here (docs/performance.md, "Kernels after issue 8"),
# but the binary may not start on an older CPU. So it is the default of a local build only:
# packages and shared installs pass -DGRANHYDRO_NATIVE=OFF (portable x86-64), and it defaults OFF
# when cross-compiling, for a GPU Kokkos (nvcc_wrapper), when the Kokkos build already names a CPU
# (Kokkos_ARCH_*, which adds its own -march to Kokkos::kokkos), or when the compiler lacks it.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native GRANHYDRO_HAS_MARCH_NATIVE)
set(_native_default OFF)
if(GRANHYDRO_HAS_MARCH_NATIVE AND NOT CMAKE_CROSSCOMPILING AND NOT Kokkos_ARCH
   AND NOT "CUDA" IN_LIST Kokkos_DEVICES AND NOT "HIP" IN_LIST Kokkos_DEVICES)
  set(_native_default ON)
endif()
option(GRANHYDRO_NATIVE "Compile for the building CPU (-march=native); OFF for portable packages" ${_native_default})
if(GRANHYDRO_NATIVE)
  if(NOT GRANHYDRO_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "GRANHYDRO_NATIVE=ON, but ${CMAKE_CXX_COMPILER} does not accept -march=native")
  endif()
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()
message(STATUS "granhydro: native code generation (GRANHYDRO_NATIVE) ${GRANHYDRO_NATIVE}")
# Two code-generation flags for the host compiler, neither changing a result:
# -fno-math-errno: sqrt never sets errno; otherwise gcc guards every sqrt with a branch to the
#   library call (for errno on a negative argument), which keeps the primitives kernel from
#   vectorising. granhydro never reads errno after a math function.
# -ffp-contract=off: no a*b+c fused into an FMA behind the code's back (g++ does it by default,
#   in C++ even under -std=c++17, once -march allows FMA). Then a vectorised loop and its scalar
#   remainder, or a native and a portable build, round identically: the primitives kernel's fast
#   path and its per-cell path must agree bit for bit, or a restarted run drifts from the
#   continuous one (Restart.TwoNStepsEqualNPlusRestartPlusN).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT "CUDA" IN_LIST Kokkos_DEVICES AND NOT "HIP" IN_LIST Kokkos_DEVICES)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno> $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
endif()

if(GRANHYDRO_MPI)
  find_package(MPI REQUIRED COMPONENTS C CXX)
  message(STATUS "granhydro: MPI ${MPI_CXX_VERSION} (${MPI_CXX_LIBRARY_VERSION_STRING})")
  # A parallel HDF5 (Debian: libhdf5-openmpi-dev) lets the ranks write each snapshot and checkpoint
  # together (io/hdf5_parallel.hpp); with a serial one they gather onto rank 0, which writes.
  # -DHDF5_PREFER_PARALLEL=OFF keeps the serial one.
  if(NOT DEFINED HDF5_PREFER_PARALLEL)
    set(HDF5_PREFER_PARALLEL TRUE)
  endif()
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(GRANHYDRO_MPI)
  if(HDF5_IS_PARALLEL)
    message(STATUS "granhydro: parallel HDF5: snapshots and checkpoints written by every rank (MPI-IO)")
  else()
    message(STATUS "granhydro: serial HDF5: a decomposed run gathers its output onto rank 0 "
                   "(a parallel HDF5, libhdf5-openmpi-dev, gives collective writes)")
  endif()
endif()
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)  # toml++, the TOML reader of src/config/

# The commit a binary is built from, found at every build (cmake/git_commit.cmake), not once at
# configure time: an incremental build after a commit would otherwise report the old one.
set(GRANHYDRO_GIT_COMMIT_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${CMAKE_BINARY_DIR}/generated/granhydro/git_commit.hpp -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${GRANHYDRO_GIT_COMMIT_ARGS})
add_custom_target(granhydro_git_commit COMMAND ${CMAKE_COMMAND} ${GRANHYDRO_GIT_COMMIT_ARGS}
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/granhydro/git_commit.hpp VERBATIM)
set(GRANHYDRO_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
if(NOT GRANHYDRO_BUILD_TYPE)
  set(GRANHYDRO_BUILD_TYPE "multi-config")
endif()
set(GRANHYDRO_BUILD_MPI off)
if(GRANHYDRO_MPI)
  set(GRANHYDRO_BUILD_MPI on)
endif()
set(GRANHYDRO_BUILD_NATIVE off)
if(GRANHYDRO_NATIVE)
  set(GRANHYDRO_BUILD_NATIVE on)
endif()
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/granhydro/version.hpp @ONLY)

add_library(granhydro_warnings INTERFACE)
target_compile_options(granhydro_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wshadow -Werror=switch>)  # an enum case left out (a closure, a hand-written switch over problems) fails the build
if(GRANHYDRO_SANITIZE)
  target_compile_options(granhydro_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(granhydro_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
include(cmake/install.cmake)  # cmake --install: relocatable, nothing pointing back into the trees
include(cmake/package.cmake)  # cpack -G DEB: the Debian package (scripts/package.sh)
if(GRANHYDRO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANHYDRO_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  else()
    message(STATUS "granhydro: Google Benchmark not found; benchmarks skipped")
  endif()
endif()
