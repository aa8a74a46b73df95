#pragma once
// Reads a PNG file and checks its chunk structure (signature, every chunk's length and
// CRC, the IEND marker) before decoding. libpng reports damage only through its own
// stderr messages; checking first turns a truncated or corrupt file into one clear
// cfear::Error naming the file and the problem.
#include <opencv2/core.hpp>
#include <string>

namespace cfear::detail {

// Returns the decoded image with its stored depth and channels; throws cfear::Error.
cv::Mat readPngChecked(const std::string& path);

}  // namespace cfear::detail
