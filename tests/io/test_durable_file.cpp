// io/durable_file: replace_file leaves the old file or the new one, never a part, and no temporary.
#include <gtest/gtest.h>

#include <string>

#include "granhydro/io/durable_file.hpp"
#include "io_test_util.hpp"

using granhydro::IoError;
namespace fileutil = granhydro::fileutil;

TEST(DurableFile, ReplaceWritesTheWholeFileAndLeavesNoTemporary) {
  granhydro::testing::TempDir dir;
  const std::string path = dir.file("a.txt");
  fileutil::replace_file(path, std::string("old"), /*sync=*/true, "test");
  fileutil::replace_file(path, std::string("new contents"), /*sync=*/true, "test");
  const auto bytes = granhydro::testing::read_bytes(path);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "new contents");
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}

TEST(DurableFile, AFailedWriteKeepsTheOldFile) {
  granhydro::testing::TempDir dir;
  const std::string path = dir.file("a.txt");
  fileutil::replace_file(path, std::string("old"), /*sync=*/false, "test");
  {
    const granhydro::testing::FileSizeLimit limit(8);
    EXPECT_THROW(fileutil::replace_file(path, std::string(1000, 'x'), /*sync=*/true, "test"), IoError);
  }
  const auto bytes = granhydro::testing::read_bytes(path);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "old");
  EXPECT_FALSE(granhydro::testing::exists(path + ".tmp"));
}
