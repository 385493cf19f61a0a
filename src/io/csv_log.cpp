#include "granhydro/io/csv_log.hpp"

#include "granhydro/io/durable_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace granhydro {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what) {
  throw IoError("log file " + path + ": " + what + ": " + std::strerror(errno));
}

// A data row's first column as a number; false for the header (or anything that is not a row).
bool first_column(const std::string& line, double& v) {
  char* end = nullptr;
  v = std::strtod(line.c_str(), &end);
  return end != line.c_str() && (*end == ',' || *end == '\0');
}

}  // namespace

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns, double keep_below)
    : path_(path), columns_(columns.size()) {
  std::string header;
  for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
  std::vector<std::string> kept;
  if (keep_below >= 0) {
    std::ifstream in(path);
    std::string line;
    double v;
    bool same_columns = true;
    if (std::getline(in, line)) same_columns = line == header;
    while (same_columns && std::getline(in, line))
      if (first_column(line, v) && v < keep_below) kept.push_back(line);
    // A file written by a granhydro with other columns (a restart of an older run): its rows
    // cannot go under this header, so the file is kept aside whole and this one starts afresh.
    if (!same_columns) {
      in.close();
      fileutil::rename_into_place(path, path + ".old-columns", path);
    }
  }
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) fail(path, "cannot open");
  if (std::fprintf(f_, "%s\n", header.c_str()) < 0) fail(path, "write failed");
  for (const auto& l : kept)
    if (std::fprintf(f_, "%s\n", l.c_str()) < 0) fail(path, "write failed");
  if (std::fflush(f_) != 0) fail(path, "write failed");
}

CsvLog::~CsvLog() {
  if (f_) std::fclose(f_);
}

void CsvLog::write(const std::vector<CsvCell>& row) {
  if (row.size() != columns_)
    throw IoError("log file " + path_ + ": a row of " + std::to_string(row.size()) + " values for " +
                  std::to_string(columns_) + " columns");
  std::string line;
  char buf[64];
  for (const CsvCell& c : row) {
    if (c.word)
      line += c.word;
    else if (c.digits <= 0)
      line += (std::snprintf(buf, sizeof buf, "%.0f", c.value), buf);
    else
      line += (std::snprintf(buf, sizeof buf, "%.*g", c.digits, c.value), buf);
    line += ',';
  }
  if (line.empty()) line = ",";
  line.back() = '\n';
  if (std::fputs(line.c_str(), f_) < 0 || std::fflush(f_) != 0) fail(path_, "write failed");
}

}  // namespace granhydro
