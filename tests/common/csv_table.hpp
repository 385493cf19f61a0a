#pragma once
// The CSV files a run writes (history.csv, cycles.csv, cycles_summary.csv) as rows of text cells,
// and a column found by its header name: what the regression tests read them with.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace granhydro::test {

using CsvTable = std::vector<std::vector<std::string>>;

// Every line of the file split at commas, the header row first (empty when the file is missing).
inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  CsvTable rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> r;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) r.push_back(cell);
    rows.push_back(r);
  }
  return rows;
}

// The index of the column called `name` in a header row (a test failure, and 0, when absent).
inline int column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return int(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace granhydro::test
