# Tests of io/config_file: parsing, overrides, round trips, the bad-config corpus (config/bad/),
# and that docs/config.md is the current config_reference_markdown(). Included from
# tests/CMakeLists.txt, so relative source paths are relative to tests/.
granhydro_add_tests(config_tests unit 60
  config/test_config_file.cpp
  config/test_bad_configs.cpp
)
target_compile_definitions(config_tests PRIVATE
  GRANHYDRO_BAD_CONFIG_DIR="${CMAKE_CURRENT_LIST_DIR}/bad"
  GRANHYDRO_CONFIG_DOC="${PROJECT_SOURCE_DIR}/docs/config.md")

# Prints config_reference_markdown(); docs/config.md is its output.
add_executable(config_doc config/config_doc.cpp)
target_link_libraries(config_doc PRIVATE granhydro_config granhydro_warnings)

# Not part of `all`: rewrites docs/config.md in the source tree on request.
add_custom_target(config_doc_update
  COMMAND config_doc ${PROJECT_SOURCE_DIR}/docs/config.md
  DEPENDS config_doc
  COMMENT "Writing docs/config.md from config_reference_markdown()")
