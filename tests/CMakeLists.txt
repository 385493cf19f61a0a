find_package(GTest REQUIRED)
include(GoogleTest)

add_library(granhydro_test_main OBJECT common/kokkos_main.cpp)
target_link_libraries(granhydro_test_main PUBLIC Kokkos::kokkos GTest::gtest)

# granhydro_add_tests(NAME LABEL TIMEOUT sources...): one executable, each TEST a ctest entry.
function(granhydro_add_tests name label timeout)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:granhydro_test_main>)
  target_link_libraries(${name} PRIVATE granhydro_core GTest::gtest granhydro_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
                       DISCOVERY_TIMEOUT 60)
endfunction()

granhydro_add_tests(unit_tests unit 120
  unit/test_granular.cpp
  unit/test_granular_device.cpp
)

# Config parsing and the bad-config corpus (tests/config/), HDF5/XDMF/checkpoint I/O (tests/io/).
include(${CMAKE_CURRENT_SOURCE_DIR}/config/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/io/tests.cmake)
