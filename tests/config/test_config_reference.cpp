// docs/config.md is config_reference_markdown(), current, with a row per key showing its type,
// default and range.
#include <gtest/gtest.h>

#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>

#include "config_test_paths.hpp"
#include "granhydro/config/config_file.hpp"
#include "parse_helpers.hpp"

namespace {

using granhydro::SimConfig;
using granhydro_test::kMembers;

// ---- docs/config.md ----------------------------------------------------------------------

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigDocs, FileIsTheGeneratedReference) {
  const std::string md = granhydro::config_reference_markdown();
  const std::string file = read_all(granhydro_test::config_doc_path());
  ASSERT_FALSE(file.empty()) << granhydro_test::config_doc_path() << " is missing or empty";
  EXPECT_TRUE(file == md) << granhydro_test::config_doc_path()
                          << " is out of date: cmake --build --preset openmp --target config_doc_update";
}

// Each "key = value" of to_toml(defaults) is a table row of its section with that default.
TEST(ConfigDocs, EveryKeyHasARowWithItsDefault) {
  const std::string md = granhydro::config_reference_markdown();
  std::istringstream in(granhydro::to_toml(SimConfig{}));
  std::size_t rows = 0;
  std::size_t section_at = std::string::npos;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') {
      section_at = md.find("\n## " + line + "\n");
      ASSERT_NE(section_at, std::string::npos) << line;
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    const std::string row_start = "\n| `" + line.substr(0, eq) + "` | ";
    const auto row = md.find(row_start, section_at);
    ASSERT_NE(row, std::string::npos) << line;
    const std::string row_text = md.substr(row + 1, md.find('\n', row + 1) - row - 1);
    EXPECT_NE(row_text.find("| `" + line.substr(eq + 3) + "` |"), std::string::npos) << row_text;
    ++rows;
  }
  EXPECT_EQ(rows, kMembers);
}

TEST(ConfigDocs, RowsShowTypesAndRanges) {
  const std::string md = granhydro::config_reference_markdown();
  EXPECT_NE(md.find("| `nx` | integer | `168` | [1, 100000] | cells |"), std::string::npos);
  EXPECT_NE(md.find("| `e` | float | `0.7` | (0, 1] | - |"), std::string::npos);
  EXPECT_NE(md.find("| `nu_cap` | float | `0.645` | (0, granular.nu_max) | - |"), std::string::npos);
  EXPECT_NE(md.find("| `slip` | string | `\"free_slip\"` | `\"no_slip\"`, `\"free_slip\"` | - |"), std::string::npos);
  EXPECT_NE(md.find("| `transport` | boolean | `true` | `true`, `false` | - |"), std::string::npos);
  EXPECT_NE(md.find("| `dt_max` | float | `1.0` | > numerics.dt_min | t0 |"), std::string::npos);
  EXPECT_NE(md.find("| `seed` | integer | `1` | >= 0 (at most 2^63 - 1) | - |"), std::string::npos);
}

}  // namespace
