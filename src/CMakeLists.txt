# granhydro_core: the solver library (kernels, boundaries, driver, diagnostics, I/O).
# The executable in app/ is a thin command-line front end over it.

# granhydro_config: the run configuration, host only (no Kokkos); the core libraries build on it.
add_subdirectory(config)

set(GRANHYDRO_CORE_SOURCES
  physics/eos_table.cpp
  physics/hydrostatic.cpp
  numerics/primitives.cpp
  numerics/flux.cpp
  numerics/viscous_flux.cpp
  numerics/super_time_step.cpp
  numerics/update.cpp
  numerics/positivity.cpp
  numerics/timestep.cpp
  boundary/halo.cpp
  boundary/walls.cpp
  diagnostics/totals.cpp
  diagnostics/snapshot_fields.cpp
  driver/initial_state.cpp
  driver/simulation.cpp
  driver/split_step.cpp
  version_info.cpp
  io/snapshot.cpp
  io/checkpoint.cpp
  io/hdf5_util.cpp
  io/history.cpp
  io/cycle_log.cpp
  driver/run.cpp
  driver/eos_program.cpp
  driver/memory.cpp
)
list(TRANSFORM GRANHYDRO_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

# HDF5 linked statically (with szip/aec/zlib): the binary then needs only libstdc++, libgomp,
# libgcc_s and glibc (plus the CUDA driver), e.g. to carry it to a GPU machine without Debian's
# packages. The static archive does not pull in the ROS3 driver, so no curl/crypto either.
option(GRANHYDRO_HDF5_STATIC "Link HDF5, szip, aec and zlib statically" OFF)
set(GRANHYDRO_HDF5_LINK ${HDF5_C_LIBRARIES})
if(GRANHYDRO_HDF5_STATIC)
  list(GET HDF5_C_LIBRARIES 0 _h5)
  get_filename_component(_h5dir "${_h5}" DIRECTORY)
  find_library(GRANHYDRO_HDF5_A NAMES libhdf5.a libhdf5_serial.a HINTS ${_h5dir} REQUIRED)
  find_library(GRANHYDRO_SZ_A NAMES libsz.a)
  find_library(GRANHYDRO_AEC_A NAMES libaec.a)
  find_library(GRANHYDRO_Z_A NAMES libz.a REQUIRED)
  set(GRANHYDRO_HDF5_LINK ${GRANHYDRO_HDF5_A})
  foreach(_a GRANHYDRO_SZ_A GRANHYDRO_AEC_A)
    if(${_a})
      list(APPEND GRANHYDRO_HDF5_LINK ${${_a}})
    endif()
  endforeach()
  list(APPEND GRANHYDRO_HDF5_LINK ${GRANHYDRO_Z_A} ${CMAKE_DL_LIBS} m)
  message(STATUS "granhydro: HDF5 linked statically: ${GRANHYDRO_HDF5_LINK}")
endif()

function(granhydro_core_library name)
  add_library(${name} ${GRANHYDRO_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC Kokkos::kokkos granhydro_config PRIVATE granhydro_warnings)
  target_include_directories(${name} PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${name} PUBLIC ${GRANHYDRO_HDF5_LINK})
endfunction()

granhydro_core_library(granhydro_core)

# The same kernels on Kokkos::Serial, for the Serial-vs-default-backend regression test.
if(GRANHYDRO_TESTS AND "SERIAL" IN_LIST Kokkos_DEVICES AND "OPENMP" IN_LIST Kokkos_DEVICES)
  granhydro_core_library(granhydro_core_serial)
  target_compile_definitions(granhydro_core_serial PUBLIC GRANHYDRO_FORCE_SERIAL)
endif()

add_executable(granhydro app/main.cpp)
target_link_libraries(granhydro PRIVATE granhydro_core CLI11::CLI11 granhydro_warnings)
