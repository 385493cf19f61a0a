# granhydro_config: the run configuration (include/granhydro/config/) read from TOML, checked,
# overridden by --set, written back, and documented. Host code only: compiled without Kokkos, so
# the command-line program, io and tests use it without a device compiler.

# toml++ from its headers, which hold the whole library (TOML_HEADER_ONLY=1), compiled into
# toml_reader.cpp alone. Debian's tomlplusplus::tomlplusplus target would instead link
# libtomlplusplus.so (TOML_HEADER_ONLY=0), one more shared library at run time: the carried
# GPU binary is meant to need only libstdc++, libgomp, libgcc_s and glibc (docs/portability.md).
# So only the target's include directory is taken; header-only and shared builds of toml++ both
# provide one. TOML_ENABLE_FORMATTERS=0: granhydro writes its own TOML (to_toml, value_text.cpp).
add_library(granhydro_tomlplusplus INTERFACE)
target_include_directories(granhydro_tomlplusplus SYSTEM INTERFACE
  $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(granhydro_tomlplusplus INTERFACE TOML_HEADER_ONLY=1 TOML_ENABLE_FORMATTERS=0)

add_library(granhydro_config STATIC
  key_table.cpp           # the keys and the lookups; a new key touches this and run_config.hpp only
  toml_reader.cpp         # TOML text -> SimConfig through toml++, and the text's lines and columns
  syntax_error.cpp        # messages for text that is not TOML
  toml_guard.cpp          # what toml++ 3.3 must not be given; delete at toml++ >= 3.4
  assign.cpp              # a value into its key's member; --set
  validate.cpp            # ranges, cross-key and [problem] checks, the end of the run, restarts
  value_text.cpp          # values as TOML and as words, "did you mean", to_toml
  reference_markdown.cpp  # docs/config.md
  config_file.cpp         # the public entry points
  layer_mass.cpp
  sweep_plan.cpp
)
target_include_directories(granhydro_config PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granhydro_config PRIVATE granhydro_warnings granhydro_tomlplusplus)
# Linked into the kernel library, which is a shared library under BUILD_SHARED_LIBS=ON.
set_target_properties(granhydro_config PROPERTIES POSITION_INDEPENDENT_CODE ON)
