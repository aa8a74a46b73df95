#include "text_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cfear/error.h"

namespace cfear::cli {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}
}  // namespace

CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open CSV file");
  CsvTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw Error(path, "empty CSV file");
  const auto header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i) t.columns[header[i]] = i;
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(split(line));
  return t;
}

double CsvTable::number(const std::vector<std::string>& row, const std::string& column) const {
  const auto it = columns.find(column);
  if (it == columns.end()) throw Error(path, "no column '" + column + "'");
  if (it->second >= row.size()) throw Error(path, "a row has too few fields");
  char* end = nullptr;
  const double v = std::strtod(row[it->second].c_str(), &end);
  if (end == row[it->second].c_str() || *end != '\0' || !std::isfinite(v))
    throw Error(path, "'" + row[it->second] + "' in column " + column + " is not a number");
  return v;
}

}  // namespace cfear::cli
