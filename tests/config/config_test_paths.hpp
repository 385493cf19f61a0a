#pragma once
// Where the config tests find their files. tests.cmake passes the paths as compile definitions;
// a compile without them (scripts/kokkos5-compile-check.sh only compiles) falls back to the
// paths relative to this header, so the sources build either way.
#include <filesystem>
#include <string>

namespace granhydro_test {

// tests/config/bad: the bad-config corpus.
inline std::string bad_config_dir() {
#ifdef GRANHYDRO_BAD_CONFIG_DIR
  return GRANHYDRO_BAD_CONFIG_DIR;
#else
  return (std::filesystem::path(__FILE__).parent_path() / "bad").string();
#endif
}

// tests/config/good: configs that use TOML beyond the plain `key = value` and must parse.
inline std::string good_config_dir() {
#ifdef GRANHYDRO_GOOD_CONFIG_DIR
  return GRANHYDRO_GOOD_CONFIG_DIR;
#else
  return (std::filesystem::path(__FILE__).parent_path() / "good").string();
#endif
}

// docs/config.md: must equal config_reference_markdown().
inline std::string config_doc_path() {
#ifdef GRANHYDRO_CONFIG_DOC
  return GRANHYDRO_CONFIG_DOC;
#else
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "docs" / "config.md").string();
#endif
}

}  // namespace granhydro_test
