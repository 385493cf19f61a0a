# granhydro_analysis: measures of the pattern from host arrays (the sweep's table), host code
# only, no Kokkos and no files.
add_library(granhydro_analysis STATIC column_pattern.cpp)
target_include_directories(granhydro_analysis PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granhydro_analysis PRIVATE granhydro_warnings)
