// Fuzzes what the Navtech decoders read from the pixels: the per-row metadata (int64
// timestamp, encoder count, flag) and the checks on them. Mutated PNG bytes rarely survive
// zlib, so here the input is the pixels and the harness encodes a valid 8-bit gray PNG of the
// right width. Input: 3 header bytes, then the rows' leading bytes.
//   byte 0: 0 decodeOxfordScan (3779 wide), 1 decodeBoreasScan CIR304-H (3371), 2 Boreas RAS6
//           (6859), 3 decodeNavtechPng of 11 + (byte 2 % 64 + 1) columns; bit 2: flag_is_valid
//   byte 1: how many leading bytes of each row the input gives (11 + byte 1, at most the width);
//           the rest of each row is zero, so a few bytes per row make a full-width scan
//   the rest: the rows, one after the other (at most 512 rows; incomplete last row dropped)
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kHeader = 3;
  constexpr int kMaxRows = 512;  // the datasets have 400
  if (size < kHeader) return 0;
  const int mode = data[0] & 3;
  const int small_bins = data[2] % 64 + 1;
  const int bins = mode == 0   ? cfear::kOxfordBins
                   : mode == 1 ? cfear::kBoreasCir304Bins
                   : mode == 2 ? cfear::kBoreasRas6Bins
                               : small_bins;
  const int width = bins + cfear::kNavtechMetadataColumns;
  const int given = std::min(width, cfear::kNavtechMetadataColumns + data[1]);
  const int rows = static_cast<int>(std::min<std::size_t>((size - kHeader) / given, kMaxRows));
  if (rows < 1) return 0;

  cv::Mat image(rows, width, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < rows; ++r)
    std::memcpy(image.ptr<std::uint8_t>(r), data + kHeader + static_cast<std::size_t>(r) * given,
                given);
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 1}))
    cfear::fuzz::fail("OpenCV could not encode a " + std::to_string(rows) + " x " +
                      std::to_string(width) + " image");
  const std::string path = cfear::fuzz::writeInputFile(png.data(), png.size(), "scan.png");
  try {
    if (mode == 0) {
      cfear::decodeOxfordScan(path);
    } else if (mode == 3) {
      cfear::decodeNavtechPng(path, {small_bins}, (data[0] & 4) != 0);
    } else {
      cfear::decodeBoreasScan(path);
    }
  } catch (const cfear::Error&) {
    // A refused scan (timestamps not increasing, encoder count too high, ...): expected.
  }
  return 0;
}
