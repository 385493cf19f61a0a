find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs are listed by running them after linking (gtest discovery, no Kokkos started),
# and a CUDA program does not load without the driver's libcuda.so.1: on a machine without one
# the build stops there. Say so at configure time, with the remedy scripts/gpu-check.sh applies.
if("CUDA" IN_LIST Kokkos_DEVICES)
  execute_process(COMMAND ldconfig -p OUTPUT_VARIABLE _ldcache ERROR_QUIET)
  set(_libcuda_found FALSE)
  if(_ldcache MATCHES "libcuda\\.so\\.1 ")
    set(_libcuda_found TRUE)
  endif()
  string(REPLACE ":" ";" _ldpath "$ENV{LD_LIBRARY_PATH}")
  foreach(_dir IN LISTS _ldpath)
    if(_dir AND EXISTS "${_dir}/libcuda.so.1")
      set(_libcuda_found TRUE)
    endif()
  endforeach()
  if(NOT _libcuda_found)
    set(_stubs "<CUDA toolkit>/lib64/stubs")
    if(CUDAToolkit_LIBRARY_DIR)
      set(_stubs "${CUDAToolkit_LIBRARY_DIR}/stubs")
    endif()
    message(WARNING "granhydro: no libcuda.so.1 here (no CUDA driver), so the test programs cannot be "
            "listed after they link. Build with LD_LIBRARY_PATH naming a folder that holds a link "
            "libcuda.so.1 -> ${_stubs}/libcuda.so, as scripts/gpu-check.sh build does "
            "(docs/portability.md, \"A CUDA build here\")")
  endif()
endif()

add_library(granhydro_test_main OBJECT common/kokkos_main.cpp)
target_link_libraries(granhydro_test_main PUBLIC Kokkos::kokkos GTest::gtest)

# granhydro_add_tests(NAME LABEL TIMEOUT sources...): one executable, each TEST a ctest entry.
function(granhydro_add_tests name label timeout)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:granhydro_test_main>)
  target_link_libraries(${name} PRIVATE granhydro_app granhydro_kernels Kokkos::kokkos GTest::gtest granhydro_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  if(label STREQUAL "long")
    # alone, on both cores: nothing else runs beside it
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} RUN_SERIAL TRUE
                         ENVIRONMENT "OMP_NUM_THREADS=2;OMP_PROC_BIND=spread;OMP_PLACES=threads"
                         DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# granhydro_add_host_tests(NAME LABEL TIMEOUT LIBRARY sources...): tests of host code alone (config/,
# io/), linked with that library and GoogleTest's own main: no Kokkos, as the code they test.
function(granhydro_add_host_tests name label timeout library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest GTest::gtest_main granhydro_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} DISCOVERY_TIMEOUT 60)
endfunction()

granhydro_add_tests(unit_tests unit 120
  unit/test_granular.cpp
  unit/test_granular_device.cpp
  unit/test_closures.cpp
  unit/test_mass_fraction.cpp
  unit/test_mass_percentile.cpp
  unit/test_memory.cpp
  unit/test_rkl2_coefficients.cpp
  unit/test_loops.cpp
  unit/test_halo_split.cpp
  unit/test_primitives.cpp
  unit/test_row_kernels.cpp
  unit/test_box_ghosts.cpp
  unit/test_schedule.cpp
  unit/test_tallies.cpp
)

# Config parsing and the bad-config corpus (tests/config/), HDF5/XDMF/checkpoint I/O (tests/io/).
include(${CMAKE_CURRENT_SOURCE_DIR}/config/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/io/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/analysis/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/tests.cmake)
# The problem set-ups (src/problems/) and the Riemann configs run from the command line.
include(${CMAKE_CURRENT_SOURCE_DIR}/problems/tests.cmake)
# The MPI domain decomposition (under mpirun when built with GRANHYDRO_MPI).
include(${CMAKE_CURRENT_SOURCE_DIR}/parallel/tests.cmake)
# The package, unpacked and moved, and the notebook (tests/install/).
include(${CMAKE_CURRENT_SOURCE_DIR}/install/tests.cmake)

granhydro_add_tests(verification_tests verification 600
  verification/test_conservation.cpp
  verification/test_homogeneous.cpp
  verification/test_free_fall.cpp
  verification/test_shocks.cpp
  verification/test_layer.cpp
  verification/test_shaken.cpp
  verification/test_positivity.cpp
  verification/test_walls.cpp
  verification/test_super_time_step.cpp
  verification/test_garzo_dufty.cpp
)

granhydro_add_tests(long_tests long 1800
  verification/test_long.cpp
)
target_compile_definitions(verification_tests PRIVATE GRANHYDRO_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
target_compile_definitions(long_tests PRIVATE GRANHYDRO_CONFIGS="${PROJECT_SOURCE_DIR}/configs")

# Serial and the default backend give the same answer, byte for byte (tests/regression/).
if(TARGET granhydro_kernels_serial)
  add_executable(backend_run_default regression/backend_run.cpp)
  target_link_libraries(backend_run_default PRIVATE granhydro_kernels Kokkos::kokkos granhydro_warnings)
  add_executable(backend_run_serial regression/backend_run.cpp)
  target_link_libraries(backend_run_serial PRIVATE granhydro_kernels_serial Kokkos::kokkos granhydro_warnings)
  set(_bin ${CMAKE_CURRENT_BINARY_DIR}/backend_run)
  file(MAKE_DIRECTORY ${_bin})
  add_test(NAME backend.run_default COMMAND backend_run_default ${_bin}/default.bin)
  add_test(NAME backend.run_serial COMMAND backend_run_serial ${_bin}/serial.bin)
  add_test(NAME backend.serial_equals_default
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_bin}/default.bin ${_bin}/serial.bin)
  set_tests_properties(backend.run_default PROPERTIES FIXTURES_SETUP backend_runs LABELS regression
                       ENVIRONMENT "OMP_NUM_THREADS=2;OMP_PROC_BIND=false")
  set_tests_properties(backend.run_serial PROPERTIES FIXTURES_SETUP backend_runs LABELS regression)
  set_tests_properties(backend.serial_equals_default PROPERTIES FIXTURES_REQUIRED backend_runs LABELS regression)
endif()

# The program as users run it: restarts, output folders, bad configs on the command line, kills.
granhydro_add_tests(regression_tests regression 300
  regression/test_restart.cpp
  regression/test_cycles.cpp
  regression/test_step_diagnostics.cpp
  regression/test_eos_table.cpp
)
add_test(NAME cli.bad_configs_exit_2_and_write_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_bad_configs.sh $<TARGET_FILE:granhydro>
                 ${CMAKE_CURRENT_SOURCE_DIR}/config/bad)
add_test(NAME cli.sigkill_during_checkpoints_then_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/kill_restart.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.signals_and_wall_limit_checkpoint_and_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/signal_and_wall_limit.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.huge_grid_refused_before_writing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_huge_grid.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.restart_into_another_runs_folder_needs_overwrite
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_restart_other_folder.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.restart_refuses_physics_overrides
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_restart_overrides.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.eos_table_stdout_no_clobber_readable_bounds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_eos_table.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.live_run_holds_its_output_folder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_folder_lock.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.exit_codes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_exit_codes.sh $<TARGET_FILE:granhydro>)
add_test(NAME cli.sweep_resumes_after_kill_without_redoing_frequencies
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli_sweep_resume.sh $<TARGET_FILE:granhydro>)
set_tests_properties(cli.sweep_resumes_after_kill_without_redoing_frequencies PROPERTIES LABELS regression TIMEOUT 300)
set_tests_properties(cli.live_run_holds_its_output_folder PROPERTIES LABELS regression TIMEOUT 120)
set_tests_properties(cli.bad_configs_exit_2_and_write_nothing cli.sigkill_during_checkpoints_then_restart
                     cli.signals_and_wall_limit_checkpoint_and_restart cli.huge_grid_refused_before_writing
                     cli.restart_into_another_runs_folder_needs_overwrite cli.restart_refuses_physics_overrides
                     cli.eos_table_stdout_no_clobber_readable_bounds cli.exit_codes
                     PROPERTIES LABELS regression TIMEOUT 300)
