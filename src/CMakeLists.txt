# The house has two kinds of library (docs/architecture.md):
# - host code, compiled by the host compiler alone and never seeing Kokkos: granhydro_config
#   (config/: the run configuration, the key table, TOML), granhydro_io (io/: files) and
#   granhydro_analysis (analysis/: measures of the pattern from host arrays) and granhydro_app
#   (app/: the commands, exit codes, signals, output folders, the sweep);
# - device code, granhydro_kernels: physics, mesh, numerics, boundary, diagnostics, problems and
#   the driver, built against Kokkos (by nvcc in a CUDA build: Kokkos's launcher hands only the
#   targets that use Kokkos to nvcc_wrapper when CMAKE_CXX_COMPILER is the host compiler).
# Kokkos is a PRIVATE dependency of the kernels, so a host target that includes a Kokkos header
# does not compile: the seam is kept by the build, not by convention.
add_subdirectory(config)
add_subdirectory(parallel)
add_subdirectory(io)
add_subdirectory(analysis)

set(GRANHYDRO_KERNEL_SOURCES
  physics/eos_table.cpp
  physics/hydrostatic.cpp
  numerics/primitives.cpp
  numerics/flux.cpp
  numerics/viscous_flux.cpp
  numerics/super_time_step.cpp
  numerics/parabolic_stage.cpp
  numerics/update.cpp
  numerics/positivity.cpp
  numerics/timestep.cpp
  boundary/halo.cpp
  boundary/block_halo.cpp
  boundary/box_ghosts.cpp
  boundary/ghost_cells.cpp
  boundary/walls.cpp
  diagnostics/totals.cpp
  diagnostics/snapshot_fields.cpp
  problems/problem.cpp
  problems/shaken_layer.cpp
  problems/riemann.cpp
  problems/uniform.cpp
  problems/sound_wave.cpp
  problems/shear_wave.cpp
  driver/simulation.cpp
  driver/split_step.cpp
  driver/state_transfer.cpp
  driver/campaign.cpp
  driver/campaign_logs.cpp
  driver/schedule.cpp
  driver/eos_program.cpp
  driver/memory.cpp
  driver/kokkos_session.cpp
  version_info.cpp
)
list(TRANSFORM GRANHYDRO_KERNEL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

function(granhydro_kernel_library name)
  add_library(${name} ${GRANHYDRO_KERNEL_SOURCES})
  add_dependencies(${name} granhydro_git_commit)  # version_info.cpp reads the commit of this build
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC granhydro_config granhydro_io granhydro_parallel PRIVATE Kokkos::kokkos
                        granhydro_warnings)
endfunction()

granhydro_kernel_library(granhydro_kernels)

# The same kernels on Kokkos::Serial, for the Serial-vs-default-backend regression test.
if(GRANHYDRO_TESTS AND "SERIAL" IN_LIST Kokkos_DEVICES AND "OPENMP" IN_LIST Kokkos_DEVICES)
  granhydro_kernel_library(granhydro_kernels_serial)
  target_compile_definitions(granhydro_kernels_serial PUBLIC GRANHYDRO_FORCE_SERIAL)
endif()

add_subdirectory(app)
