#pragma once
// What a PCD file's header promises, checked against the file before anyone trusts it. PCL's
// reader crashes on a file that is not a PCD file (a segmentation fault on "garbage\n", PCL
// 1.13) and its ASCII writer reports success on a full disk, so PCD files are checked here
// both before reading and after writing. The rules are the PCD v0.7 format's: FIELDS, SIZE
// (1, 2, 4 or 8), TYPE and COUNT name the same number of fields, WIDTH x HEIGHT = POINTS, DATA
// is ascii, binary or binary_compressed; binary data is exactly POINTS x the point's bytes,
// ASCII data one complete line per point.
#include <cstddef>
#include <string>

namespace cfear {

struct PcdLayout {
  std::size_t points = 0;
  std::size_t point_bytes = 0;  // the fields' SIZE x COUNT, summed
  std::string data;             // "ascii", "binary" or "binary_compressed"
};

// Throws cfear::Error(where, problem) for a missing, malformed or incomplete file.
PcdLayout checkPcdFile(const std::string& file, const std::string& where);

}  // namespace cfear
