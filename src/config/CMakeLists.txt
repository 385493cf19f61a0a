# granhydro_config: the run configuration, its key table and the TOML reader; host code only.
add_library(granhydro_config STATIC config_file.cpp problem_checks.cpp)
target_include_directories(granhydro_config PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granhydro_config PRIVATE granhydro_warnings)
