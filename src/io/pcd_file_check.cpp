#include "cfear/io/pcd_file_check.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cfear/error.h"

namespace cfear {

namespace {

std::vector<std::string> tokensAfterKey(std::istringstream& line) {
  std::vector<std::string> tokens;
  for (std::string t; line >> t;) tokens.push_back(t);
  return tokens;
}

bool wholeNumber(const std::string& token, std::size_t& value) {
  if (token.empty() || token.size() > 15 ||
      token.find_first_not_of("0123456789") != std::string::npos)
    return false;
  value = std::stoull(token);
  return true;
}

}  // namespace

PcdLayout checkPcdFile(const std::string& file, const std::string& where) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw Error(where, "not a PCD file: a folder, device or pipe");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(where, "PCD file not found or not readable");
  std::vector<std::string> fields, sizes, types, counts;
  std::size_t width = 0, height = 1, header_points = 0;
  bool have_points = false, have_width = false;
  PcdLayout layout;
  std::string line;
  const auto bad = [&](const std::string& what) {
    throw Error(where, "not a PCD file (" + what + ")");
  };
  for (int n = 0; layout.data.empty(); ++n) {
    if (n > 64 || !std::getline(in, line)) bad("no DATA line in its header");
    if (line.empty() || line[0] == '#') continue;
    std::istringstream tokens(line);
    std::string key;
    tokens >> key;
    const auto values = tokensAfterKey(tokens);
    const auto number = [&](std::size_t& v) {
      if (values.size() != 1 || !wholeNumber(values[0], v)) bad(key + " is not one whole number");
    };
    if (key == "FIELDS")
      fields = values;
    else if (key == "SIZE")
      sizes = values;
    else if (key == "TYPE")
      types = values;
    else if (key == "COUNT")
      counts = values;
    else if (key == "WIDTH")
      number(width), have_width = true;
    else if (key == "HEIGHT")
      number(height);
    else if (key == "POINTS")
      number(header_points), have_points = true;
    else if (key == "DATA")
      layout.data = values.empty() ? "?" : values[0];
    else if (key != "VERSION" && key != "VIEWPOINT")
      bad("unknown header line '" + key + "'");
  }
  if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size()))
    bad("FIELDS, SIZE, TYPE and COUNT do not name the same fields");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    std::size_t size = 0, count = 1;
    if (!wholeNumber(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      bad("SIZE " + sizes[i] + " of field " + fields[i]);
    if (!counts.empty() && (!wholeNumber(counts[i], count) || count == 0 || count > 100000))
      bad("COUNT " + counts[i] + " of field " + fields[i]);
    if (types[i] != "F" && types[i] != "I" && types[i] != "U") bad("TYPE " + types[i]);
    layout.point_bytes += size * count;
  }
  constexpr std::size_t kMaxPoints = 1000000000;  // a radar scan has under a million
  if (width > kMaxPoints || height > kMaxPoints || width * height > kMaxPoints)
    bad("WIDTH x HEIGHT over 10^9 points");
  if (!have_width || (have_points && header_points != width * height))
    bad("WIDTH x HEIGHT is not POINTS");
  layout.points = width * height;
  if (layout.data != "ascii" && layout.data != "binary" && layout.data != "binary_compressed")
    bad("DATA " + layout.data);
  const std::streamoff header_bytes = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff body = in.tellg() - header_bytes;
  bool complete = true;
  if (layout.data == "binary") {
    complete = body == static_cast<std::streamoff>(layout.points * layout.point_bytes);
  } else if (layout.data == "ascii") {
    std::size_t lines = 0;
    char last = '\n';
    in.seekg(header_bytes);
    for (char c; in.get(c);) {
      lines += c == '\n';
      last = c;
    }
    complete = lines == layout.points && last == '\n';
  } else {
    // Two little-endian uint32: the compressed and uncompressed sizes. PCL allocates what the
    // header claims before it decompresses: check both against the file and the layout first.
    unsigned char sizes[8] = {};
    in.seekg(header_bytes);
    complete = body >= 8 && in.read(reinterpret_cast<char*>(sizes), 8);
    const auto le32 = [&](int at) {
      return std::uint64_t{sizes[at]} | std::uint64_t{sizes[at + 1]} << 8 |
             std::uint64_t{sizes[at + 2]} << 16 | std::uint64_t{sizes[at + 3]} << 24;
    };
    if (complete) {
      const std::uint64_t compressed = le32(0), uncompressed = le32(4);
      complete = compressed <= static_cast<std::uint64_t>(body - 8);
      if (complete && uncompressed != layout.points * layout.point_bytes)
        bad("its compressed data claims " + std::to_string(uncompressed) + " bytes for " +
            std::to_string(layout.points) + " points of " + std::to_string(layout.point_bytes) +
            " bytes");
      // LZF expands a byte to at most about 100 (a back-reference of 264 bytes in 3).
      if (complete && uncompressed > 128 * (compressed + 16))
        bad("its compressed data of " + std::to_string(compressed) + " bytes cannot hold " +
            std::to_string(uncompressed));
    }
  }
  if (!complete)
    throw Error(where, "PCD file incomplete (disk full?): " + std::to_string(body) + " bytes of " +
                           layout.data + " data for " + std::to_string(layout.points) + " points");
  return layout;
}

}  // namespace cfear
