#include "io/text_lines.h"

#include <fstream>

#include "cfear/error.h"
#include "cfear/io/input_file.h"

namespace cfear::detail {

std::vector<std::string> readLines(const std::string& path, const std::string& what) {
  std::ifstream in = openInputFile(path, what);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if (in.bad()) throw Error(path, "read error in " + what);
  return lines;
}

}  // namespace cfear::detail
