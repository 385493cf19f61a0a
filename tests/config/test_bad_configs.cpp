// The bad-config corpus: every tests/config/bad/*.toml must be rejected with a ConfigError whose
// one-line message starts with "PATH:LINE: " and contains the substring given on the file's
// first line, "# expect: <substring>". Each file is its own test (BadConfigs/BadConfig.*), so
// ctest names the file that regressed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config_test_paths.hpp"
#include "granhydro/config/config_file.hpp"

namespace {

std::vector<std::string> corpus_files() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(granhydro_test::bad_config_dir(), ec))
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// The substring after "# expect: " on the first line, or "" when the line is missing.
std::string expectation(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  const std::string tag = "# expect: ";
  return line.rfind(tag, 0) == 0 ? line.substr(tag.size()) : "";
}

class BadConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(BadConfig, IsRejectedWithItsMessage) {
  const std::string path = GetParam();
  const std::string expected = expectation(path);
  ASSERT_FALSE(expected.empty()) << path << ": the first line must be '# expect: <substring>'";
  std::string message;
  try {
    granhydro::parse_config_file(path);
  } catch (const granhydro::ConfigError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << path << " was accepted";
  EXPECT_NE(message.find(expected), std::string::npos) << "expected: " << expected << "\n     got: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  // The message is placed at a line of the file: "PATH:LINE: ...".
  ASSERT_EQ(message.rfind(path + ":", 0), 0u) << message;
  const std::size_t p = path.size() + 1;
  EXPECT_TRUE(p < message.size() && std::isdigit(static_cast<unsigned char>(message[p]))) << message;
}

// Test names from file names: "nu_cap-ge-nu_max.toml" -> "nu_cap_ge_nu_max".
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(BadConfigs, BadConfig, ::testing::ValuesIn(corpus_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadConfig);  // an empty folder fails the test below instead

TEST(BadConfigCorpus, HasAtLeastThirtyFiles) {
  EXPECT_GE(corpus_files().size(), 30u) << granhydro_test::bad_config_dir();
}

}  // namespace
