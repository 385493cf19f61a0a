# Tests of config/: parsing, overrides, round trips, the bad-config corpus (config/bad/), the
# good-config corpus (config/good/), and that docs/config.md is the current
# config_reference_markdown(). They need no solver: granhydro_config and GoogleTest's own main,
# no Kokkos. Included from tests/CMakeLists.txt, so relative source paths are relative to tests/.
add_executable(config_tests
  config/test_config_file.cpp
  config/test_config_reference.cpp
  config/test_config_messages.cpp
  config/test_toml_syntax.cpp
  config/test_bad_configs.cpp
  config/test_good_configs.cpp
  config/test_sweep_plan.cpp
)
target_link_libraries(config_tests PRIVATE granhydro_config GTest::gtest_main granhydro_warnings)
target_compile_definitions(config_tests PRIVATE
  GRANHYDRO_BAD_CONFIG_DIR="${CMAKE_CURRENT_LIST_DIR}/bad"
  GRANHYDRO_GOOD_CONFIG_DIR="${CMAKE_CURRENT_LIST_DIR}/good"
  GRANHYDRO_CONFIG_DOC="${PROJECT_SOURCE_DIR}/docs/config.md")
gtest_discover_tests(config_tests PROPERTIES LABELS unit TIMEOUT 60 DISCOVERY_TIMEOUT 60)

# Prints config_reference_markdown(); docs/config.md is its output.
add_executable(config_doc config/config_doc.cpp)
target_link_libraries(config_doc PRIVATE granhydro_config granhydro_warnings)

# Not part of `all`: rewrites docs/config.md in the source tree on request.
add_custom_target(config_doc_update
  COMMAND config_doc ${PROJECT_SOURCE_DIR}/docs/config.md
  DEPENDS config_doc
  COMMENT "Writing docs/config.md from config_reference_markdown()")
