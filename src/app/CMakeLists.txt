# granhydro_app: the commands behind the program (run, check), host code only; the executable is
# main.cpp's command line over it. The tests call run_program() directly.
add_library(granhydro_app STATIC run_program.cpp check_program.cpp program_checks.cpp stop_signals.cpp
  sweep_program.cpp sweep_table.cpp install_location.cpp folder_lock.cpp)
target_link_libraries(granhydro_app PUBLIC granhydro_kernels granhydro_config granhydro_io PRIVATE granhydro_analysis
  granhydro_warnings)

add_executable(granhydro main.cpp)
target_link_libraries(granhydro PRIVATE granhydro_app CLI11::CLI11 granhydro_warnings)
# build/<preset>/src/granhydro, where the README, the scripts and the tests look for it
set_target_properties(granhydro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)
# Its objects are host code, but its link pulls in the kernels: Kokkos's link options (-fopenmp;
# in a CUDA build -DKOKKOS_DEPENDENCE, which sends the link through nvcc_wrapper) go on the link
# line only. (A PRIVATE dependency's link options do not travel through $<LINK_ONLY:>.)
target_link_options(granhydro PRIVATE $<TARGET_PROPERTY:Kokkos::kokkoscore,INTERFACE_LINK_OPTIONS>)
