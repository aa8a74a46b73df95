// Fuzzes the Navtech PNG decoders with whole files: the chunk check, libpng (through OpenCV)
// and the decoders' shape and metadata checks. Input: one selector byte, then the file.
//   bits 0-1: 0 decodeOxfordScan, 1 decodeBoreasScan, 2 decodeMulranPolarPng, 3 decodeNavtechPng
//             with small widths allowed too (1..64 bins, so small synthetic images get through)
//   bit 2:    flag_is_valid for decodeNavtechPng
//   bit 7:    recompute every chunk's CRC before writing the file. The decoder refuses a chunk
//             whose CRC does not match, so without this nearly every mutation stops at the CRC
//             check and never reaches libpng or the row decoding; with it clear, the check
//             itself is fuzzed.
// A cfear::Error is the expected answer to a bad file; anything else escaping is a finding.
#include <zlib.h>

#include <cstdint>
#include <vector>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "fuzz_support.h"

namespace {

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}

// Walks the chunks as the decoder does and stores the right CRC in each complete one.
void repairCrcs(std::vector<std::uint8_t>& png) {
  std::size_t pos = 8;
  while (pos + 12 <= png.size()) {
    const std::uint32_t length = bigEndian32(&png[pos]);
    if (length > png.size() - pos - 12) return;
    const auto crc = static_cast<std::uint32_t>(crc32(0L, &png[pos + 4], length + 4));
    for (int i = 0; i < 4; ++i) png[pos + 8 + length + i] = std::uint8_t(crc >> (24 - 8 * i));
    if (png[pos + 4] == 'I' && png[pos + 5] == 'E' && png[pos + 6] == 'N' && png[pos + 7] == 'D')
      return;
    pos += 12 + length;
  }
}

std::vector<int> smallAndDatasetWidths() {
  std::vector<int> bins;
  for (int b = 1; b <= 64; ++b) bins.push_back(b);
  for (int b : {cfear::kOxfordBins, cfear::kBoreasCir304Bins, cfear::kBoreasRas6Bins})
    bins.push_back(b);
  return bins;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t selector = data[0];
  std::vector<std::uint8_t> png(data + 1, data + size);
  if (selector & 0x80) repairCrcs(png);
  // decodeMulranPolarPng takes the scan time from the file name, so name it like a MulRan scan.
  const std::string path =
      cfear::fuzz::writeInputFile(png.data(), png.size(), "1564718976161407002.png");
  static const std::vector<int> kAllowedBins = smallAndDatasetWidths();
  try {
    switch (selector & 3) {
      case 0:
        cfear::decodeOxfordScan(path);
        break;
      case 1:
        cfear::decodeBoreasScan(path);
        break;
      case 2:
        cfear::decodeMulranPolarPng(path);
        break;
      default:
        cfear::decodeNavtechPng(path, kAllowedBins, (selector & 4) != 0);
        break;
    }
  } catch (const cfear::Error&) {
    // A refused file: the expected outcome for bad input.
  }
  return 0;
}
