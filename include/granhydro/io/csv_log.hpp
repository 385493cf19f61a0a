#pragma once
// A CSV log (history.csv, cycles.csv): a header and one row per event, flushed as written so that a
// killed run keeps every row up to the kill. The rows arrive as numbers; which columns a log has
// and what they mean is the caller's (driver/campaign_logs.cpp).
#include <cstdio>
#include <string>
#include <vector>

#include "granhydro/io/io_error.hpp"

namespace granhydro {

// One value of a row: a number with `digits` significant digits (17: reads back exactly; 0: a
// whole count), or a word.
struct CsvCell {
  double value = 0;
  int digits = 17;
  const char* word = nullptr;

  static CsvCell exact(double v) { return {v, 17, nullptr}; }
  static CsvCell digits_of(double v, int d) { return {v, d, nullptr}; }
  static CsvCell count(double v) { return {v, 0, nullptr}; }
  static CsvCell text(const char* w) { return {0, 0, w}; }
};

class CsvLog {
 public:
  // Opens path and writes the header. keep_below >= 0 (a restart): the existing file's rows whose
  // first column (a step or a cycle) is below keep_below are kept, the later ones (not reached by
  // the checkpoint) dropped; keep_below < 0 starts a new file. An existing file whose header is not
  // `columns` (written by a granhydro with other columns) is renamed to path + ".old-columns" and
  // the new file holds the header alone. Throws IoError.
  CsvLog(const std::string& path, const std::vector<std::string>& columns, double keep_below);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  // Throws IoError (disk full included, and a row whose width is not the header's).
  void write(const std::vector<CsvCell>& row);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t columns_ = 0;
  std::FILE* f_ = nullptr;
};

}  // namespace granhydro
