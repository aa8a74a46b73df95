#pragma once
// A CSV file with a header line, read strictly (the per-scan results of cfear_odometry).
#include <map>
#include <string>
#include <vector>

namespace cfear::cli {

struct CsvTable {
  std::string path;
  std::map<std::string, std::size_t> columns;
  std::vector<std::vector<std::string>> rows;
  // The number in `row` under `column`; throws cfear::Error naming the file if absent or bad.
  double number(const std::vector<std::string>& row, const std::string& column) const;
};
CsvTable readCsv(const std::string& path);

}  // namespace cfear::cli
