# granhydro_core: the solver library (kernels, boundaries, driver, diagnostics, I/O).
# The executable in app/ is a thin command-line front end over it.
set(GRANHYDRO_CORE_SOURCES
  physics/eos_table.cpp
  physics/hydrostatic.cpp
  numerics/primitives.cpp
  numerics/flux.cpp
  numerics/update.cpp
  numerics/timestep.cpp
  boundary/halo.cpp
  boundary/walls.cpp
  diagnostics/totals.cpp
  diagnostics/snapshot_fields.cpp
  driver/initial_state.cpp
  driver/simulation.cpp
  version_info.cpp
  io/config_file.cpp
  io/snapshot.cpp
  io/checkpoint.cpp
  io/hdf5_util.cpp
  io/history.cpp
  driver/run.cpp
)
list(TRANSFORM GRANHYDRO_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

function(granhydro_core_library name)
  add_library(${name} ${GRANHYDRO_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC Kokkos::kokkos PRIVATE granhydro_warnings)
  target_include_directories(${name} PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${name} PUBLIC ${HDF5_C_LIBRARIES})
endfunction()

granhydro_core_library(granhydro_core)

# The same kernels on Kokkos::Serial, for the Serial-vs-default-backend regression test.
if(GRANHYDRO_TESTS AND "SERIAL" IN_LIST Kokkos_DEVICES AND "OPENMP" IN_LIST Kokkos_DEVICES)
  granhydro_core_library(granhydro_core_serial)
  target_compile_definitions(granhydro_core_serial PUBLIC GRANHYDRO_FORCE_SERIAL)
endif()

add_executable(granhydro app/main.cpp)
target_link_libraries(granhydro PRIVATE granhydro_core CLI11::CLI11 granhydro_warnings)
