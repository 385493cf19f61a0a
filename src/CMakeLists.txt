# granhydro_core: the solver library (kernels, boundaries, driver, diagnostics, I/O).
# The executable in app/ is a thin command-line front end over it.
add_library(granhydro_core
  physics/eos_table.cpp
  version_info.cpp
  io/config_file.cpp
  io/snapshot.cpp
  io/checkpoint.cpp
)
target_include_directories(granhydro_core PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(granhydro_core PUBLIC Kokkos::kokkos PRIVATE granhydro_warnings)
target_include_directories(granhydro_core PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(granhydro_core PUBLIC ${HDF5_C_LIBRARIES})

add_executable(granhydro app/main.cpp)
target_link_libraries(granhydro PRIVATE granhydro_core CLI11::CLI11 granhydro_warnings)
