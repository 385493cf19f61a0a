// The good-config corpus: every tests/config/good/NAME.toml uses TOML beyond plain `key = value`
// lines (literal and multi-line strings, inline tables, dotted and quoted keys, other integer
// bases), which toml++ reads, and must parse to the same SimConfig as good/plain/NAME.toml, the
// same values written plainly. Several were in tests/config/bad/ while the reader was a
// hand-written subset of TOML. Each file is its own test (GoodConfigs/GoodConfig.*).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "config_test_paths.hpp"
#include "granhydro/config/config_file.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus_files() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(granhydro_test::good_config_dir(), ec))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string plain_twin(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / "plain" / p.filename()).string();
}

class GoodConfig : public ::testing::TestWithParam<std::string> {};

// to_toml writes every key exactly (the round-trip tests prove it), so equal text is an equal
// SimConfig; differing from the defaults keeps the comparison from passing vacuously.
TEST_P(GoodConfig, ParsesToTheSameConfigAsItsPlainTwin) {
  const std::string path = GetParam();
  const std::string twin = plain_twin(path);
  ASSERT_TRUE(fs::exists(twin)) << path << " needs its plain twin " << twin;
  const std::string got = granhydro::to_toml(granhydro::parse_config_file(path));
  const std::string want = granhydro::to_toml(granhydro::parse_config_file(twin));
  EXPECT_EQ(got, want) << path;
  EXPECT_NE(want, granhydro::to_toml(granhydro::SimConfig{})) << twin << " sets nothing";
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(GoodConfigs, GoodConfig, ::testing::ValuesIn(corpus_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GoodConfig);  // an empty folder fails the test below instead

TEST(GoodConfigCorpus, HasItsFiles) { EXPECT_GE(corpus_files().size(), 6u) << granhydro_test::good_config_dir(); }

}  // namespace
