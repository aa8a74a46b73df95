#pragma once
// A text file as lines, for the readers that parse them with text_fields.h.
#include <string>
#include <vector>

namespace cfear::detail {

// Reads a whole text file into lines (trailing '\r' removed); throws cfear::Error if the
// file cannot be opened.
std::vector<std::string> readLines(const std::string& path, const std::string& what);

}  // namespace cfear::detail
