# Google Benchmark microbenchmarks of the hot kernels; each reports cell-updates/s and bytes/s.
add_executable(granhydro_bench bench_main.cpp bench_kernels.cpp)
target_link_libraries(granhydro_bench PRIVATE granhydro_core benchmark::benchmark granhydro_warnings)
