# Tests of the problem set-ups (src/problems/): their initial states (unit), the wave problems
# run in-process (verification), and the Riemann configs of configs/verification/ run from the
# command line and checked from their output folder. Included from tests/CMakeLists.txt.
granhydro_add_tests(problem_tests unit 60
  problems/test_problem_states.cpp
)
granhydro_add_tests(problem_run_tests verification 300
  problems/test_problem_runs.cpp
)
target_compile_definitions(problem_run_tests PRIVATE GRANHYDRO_CONFIGS="${PROJECT_SOURCE_DIR}/configs")

# Reads a run's config.toml, snapshots.txt and last snapshot (tests/verification/exact_riemann.hpp).
add_executable(check_riemann_run ${CMAKE_CURRENT_LIST_DIR}/check_riemann_run.cpp)
target_link_libraries(check_riemann_run PRIVATE granhydro_kernels Kokkos::kokkos granhydro_warnings)

set(_riemann_cli ${CMAKE_CURRENT_LIST_DIR}/cli_riemann.sh)
# The same tolerance as tests/verification/test_shocks.cpp: L1(rho) < 0.0045 at 200 cells per unit length, HLL.
add_test(NAME cli.sod_matches_exact_riemann
         COMMAND ${_riemann_cli} $<TARGET_FILE:granhydro> $<TARGET_FILE:check_riemann_run>
                 ${PROJECT_SOURCE_DIR}/configs/verification/sod.toml exact 0.0045)
add_test(NAME cli.near_vacuum_stays_positive
         COMMAND ${_riemann_cli} $<TARGET_FILE:granhydro> $<TARGET_FILE:check_riemann_run>
                 ${PROJECT_SOURCE_DIR}/configs/verification/near_vacuum.toml positive)
set_tests_properties(cli.sod_matches_exact_riemann cli.near_vacuum_stays_positive
                     PROPERTIES LABELS verification TIMEOUT 120)
