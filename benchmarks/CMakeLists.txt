# Google Benchmark microbenchmarks of the hot kernels; each reports cell-updates/s and bytes/s.
add_executable(granhydro_bench bench_main.cpp bench_kernels.cpp)
target_link_libraries(granhydro_bench PRIVATE granhydro_kernels Kokkos::kokkos benchmark::benchmark granhydro_warnings)

# Full steps and kernels on the grids a GPU is judged by (336 x 20 x 320, 256^3); scripts/gpu-check.sh.
add_executable(granhydro_step_bench bench_step.cpp)
target_link_libraries(granhydro_step_bench PRIVATE granhydro_kernels Kokkos::kokkos benchmark::benchmark granhydro_warnings)
target_compile_definitions(granhydro_step_bench PRIVATE
  GRANHYDRO_STEP_BENCH_CONFIG="${PROJECT_SOURCE_DIR}/configs/paper/f025_3d.toml")
