// io/csv_log: the header, rows as numbers, the restart rule (rows before the checkpoint kept, later
// ones dropped), and that a failing write or a row of the wrong width is an IoError.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "granhydro/io/csv_log.hpp"
#include "io_test_util.hpp"

using granhydro::CsvCell;
using granhydro::CsvLog;
using granhydro::IoError;

namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<CsvCell> row(double step) {
  return {CsvCell::count(step), CsvCell::exact(0.1 * step), CsvCell::digits_of(2.0 / 3.0, 4),
          CsvCell::text("acoustic")};
}

}  // namespace

TEST(CsvLog, HeaderAndRowsAsNumbers) {
  granhydro::testing::TempDir dir;
  const std::string path = dir.file("log.csv");
  {
    CsvLog log(path, {"step", "time", "x", "bound"}, -1);
    log.write(row(7));
  }
  EXPECT_EQ(text_of(path), "step,time,x,bound\n7,0.70000000000000007,0.6667,acoustic\n");
}

TEST(CsvLog, RestartKeepsRowsBeforeTheCheckpointOnly) {
  granhydro::testing::TempDir dir;
  const std::string path = dir.file("log.csv");
  {
    CsvLog log(path, {"step", "time", "x", "bound"}, -1);
    for (int s = 1; s <= 5; ++s) log.write(row(s));
  }
  {
    CsvLog log(path, {"step", "time", "x", "bound"}, 3.0);  // rows 1, 2 kept; 3-5 not reached
    log.write(row(3));
  }
  std::istringstream in(text_of(path));
  std::string line, firsts;
  while (std::getline(in, line)) firsts += line.substr(0, line.find(',')) + " ";
  EXPECT_EQ(firsts, "step 1 2 3 ");
}

// A restart of a run whose log has other columns (an older granhydro): the old file is kept aside
// whole, and the new one starts with the new header, so no row sits under the wrong columns.
TEST(CsvLog, RestartOfALogWithOtherColumnsKeepsTheOldFileAside) {
  granhydro::testing::TempDir dir;
  const std::string path = dir.file("log.csv");
  {
    CsvLog log(path, {"step", "time", "bound"}, -1);
    log.write({CsvCell::count(1), CsvCell::exact(0.5), CsvCell::text("acoustic")});
  }
  const std::string old = text_of(path);
  {
    CsvLog log(path, {"step", "time", "x", "bound"}, 3.0);
    log.write(row(3));
  }
  EXPECT_EQ(text_of(path + ".old-columns"), old);
  EXPECT_EQ(text_of(path), "step,time,x,bound\n3,0.30000000000000004,0.6667,acoustic\n");
}

TEST(CsvLog, RowOfTheWrongWidthIsRefused) {
  granhydro::testing::TempDir dir;
  CsvLog log(dir.file("log.csv"), {"a", "b"}, -1);
  EXPECT_THROW(log.write({CsvCell::count(1)}), IoError);
}

TEST(CsvLog, UnwritableFolderIsAnIoErrorNamingThePath) {
  granhydro::testing::TempDir dir;
  try {
    CsvLog log(dir.file("missing/log.csv"), {"a"}, -1);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/log.csv"), std::string::npos) << e.what();
  }
}

TEST(CsvLog, FullDiskIsAnIoError) {
  granhydro::testing::TempDir dir;
  CsvLog log(dir.file("log.csv"), {"step", "time", "x", "bound"}, -1);
  const granhydro::testing::FileSizeLimit limit(64);
  EXPECT_THROW(for (int s = 0; s < 100; ++s) log.write(row(s)), IoError);
}
