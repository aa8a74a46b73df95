#pragma once
// The polar PNG layout that Oxford Radar RobotCar and Boreas share: one row per azimuth,
// 8-bit gray; bytes 0-7 a little-endian int64 timestamp (us), bytes 8-9 a little-endian
// uint16 encoder count (5600 per turn), byte 10 a flag (Oxford: 255 = measured; Boreas:
// unused, RAS6: chirp up/down), then the range bins.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/polar_scan.h"

namespace cfear {

constexpr int kNavtechMetadataColumns = 11;
constexpr int kNavtechEncoderCountsPerTurn = 5600;

// Decodes a Navtech PNG. `allowed_bins` lists the range-bin counts this dataset can have
// (width - 11); a PNG of another width is refused. `flag_is_valid`: Oxford's byte 10 is a
// validity flag, Boreas' is not (all rows then count as valid). Fills everything but the
// range resolution, offset, spin and sensor, which depend on the dataset. Throws
// cfear::Error naming the file for an unreadable, corrupt or wrongly shaped image.
PolarScan decodeNavtechPng(const std::string& path, const std::vector<int>& allowed_bins,
                           bool flag_is_valid);

// The same from pixels in memory (a ROS image, a PNG already inflated): `height` rows of
// `width` bytes, row r at pixels + r * row_stride_bytes. Fills what decodeNavtechPng fills
// but the name (left empty). Throws cfear::Error naming `where` for fewer than 12 columns,
// a height outside [2, 5600], an encoder count of 5600 or more, or a scan validatePolarScan
// refuses.
PolarScan decodeNavtechPixels(const std::uint8_t* pixels, int width, int height,
                              std::size_t row_stride_bytes, bool flag_is_valid,
                              const std::string& where);

// Writes a scan in the same layout (atomically). Encoder counts are recomputed from
// azimuth_rad; byte 10 is 255 for valid rows, 0 otherwise.
void encodeNavtechPng(const PolarScan& scan, const std::string& path);
// The rows of that layout, written to `pixels` (num_azimuths rows of 11 + num_bins bytes,
// one after the other). The scan must be valid (validatePolarScan).
void encodeNavtechPixels(const PolarScan& scan, std::uint8_t* pixels);

}  // namespace cfear
