#pragma once
// The CSV files a run writes (history.csv, cycles.csv, cycles_summary.csv, eos-table --csv) as rows
// of text cells, or of numbers by column name, and a column found by its header name: what the
// regression tests read them with.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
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

// The rows after the header as column -> number maps (a row shorter than the header lacks the last
// columns).
inline std::vector<std::map<std::string, double>> read_csv_numbers(const std::string& path) {
  const CsvTable t = read_csv(path);
  std::vector<std::map<std::string, double>> rows;
  for (size_t i = 1; i < t.size(); ++i) {
    std::map<std::string, double> r;
    for (size_t q = 0; q < t[0].size() && q < t[i].size(); ++q) r[t[0][q]] = std::strtod(t[i][q].c_str(), nullptr);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace granhydro::test
