#include "cfear/datasets/navtech_png.h"

#include <cmath>
#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "datasets/png_file.h"
#include "datasets/sequence_detail.h"

namespace cfear {

namespace {

std::int64_t readInt64LE(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return static_cast<std::int64_t>(v);
}

void writeInt64LE(std::uint8_t* p, std::int64_t value) {
  auto v = static_cast<std::uint64_t>(value);
  for (int i = 0; i < 8; ++i, v >>= 8) p[i] = static_cast<std::uint8_t>(v & 0xff);
}

std::string listOf(const std::vector<int>& values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i)
    s += (i ? (i + 1 == values.size() ? " or " : ", ") : "") + std::to_string(values[i]);
  return s;
}

}  // namespace

PolarScan decodeNavtechPng(const std::string& path, const std::vector<int>& allowed_bins,
                           bool flag_is_valid) {
  const detail::GrayImage image = detail::readGrayPng(path, [&](const detail::PngHeader& header) {
    const long long bins = static_cast<long long>(header.width) - kNavtechMetadataColumns;
    bool width_ok = false;
    for (int b : allowed_bins) width_ok = width_ok || b == bins;
    if (!width_ok)
      throw Error(path, "image is " + std::to_string(header.width) + " pixels wide (" +
                            std::to_string(bins) + " range bins); expected " +
                            listOf(allowed_bins) + " bins + 11 metadata columns");
    // One row per azimuth, and a sweep has at most one azimuth per encoder count.
    if (header.height < 2 || header.height > kNavtechEncoderCountsPerTurn)
      throw Error(path, "image has " + std::to_string(header.height) +
                            " azimuth rows (expected 2 to " +
                            std::to_string(kNavtechEncoderCountsPerTurn) + ")");
  });
  PolarScan scan = decodeNavtechPixels(image.pixels.data(), image.width, image.height,
                                       static_cast<std::size_t>(image.width), flag_is_valid, path);
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  scan.name = path.substr(slash == std::string::npos ? 0 : slash + 1,
                          dot == std::string::npos ? std::string::npos : dot - slash - 1);
  return scan;
}

PolarScan decodeNavtechPixels(const std::uint8_t* pixels, int width, int height,
                              std::size_t row_stride_bytes, bool flag_is_valid,
                              const std::string& where) {
  if (width <= kNavtechMetadataColumns)
    throw Error(where, "image is " + std::to_string(width) +
                           " pixels wide: no range bins after the 11 metadata columns");
  if (height < 2 || height > kNavtechEncoderCountsPerTurn)
    throw Error(where, "image has " + std::to_string(height) + " azimuth rows (expected 2 to " +
                           std::to_string(kNavtechEncoderCountsPerTurn) + ")");
  const int bins = width - kNavtechMetadataColumns;
  PolarScan scan;
  scan.num_azimuths = height;
  scan.num_bins = bins;
  scan.intensity.resize(static_cast<std::size_t>(height) * bins);
  scan.azimuth_rad.resize(height);
  scan.azimuth_time_us.resize(height);
  scan.valid.resize(height);
  for (int a = 0; a < height; ++a) {
    const std::uint8_t* px = pixels + static_cast<std::size_t>(a) * row_stride_bytes;
    scan.azimuth_time_us[a] = readInt64LE(px);
    const int encoder = px[8] | (px[9] << 8);
    if (encoder >= kNavtechEncoderCountsPerTurn)
      throw Error(where, "row " + std::to_string(a) + " has encoder count " +
                             std::to_string(encoder) + " (must be below 5600)");
    scan.azimuth_rad[a] = kTwoPi * encoder / kNavtechEncoderCountsPerTurn;
    scan.valid[a] = flag_is_valid ? (px[10] == 255) : 1;
    std::memcpy(scan.row(a), px + kNavtechMetadataColumns, bins);
  }
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  scan.range_resolution_m = 1.0;  // placeholder until the reader sets the dataset's value
  validatePolarScan(scan, where);
  return scan;
}

void encodeNavtechPng(const PolarScan& scan, const std::string& path) {
  validatePolarScan(scan, path);
  cv::Mat image(scan.num_azimuths, scan.num_bins + kNavtechMetadataColumns, CV_8UC1);
  encodeNavtechPixels(scan, image.ptr<std::uint8_t>(0));
  AtomicFile file(path);
  if (!cv::imwrite(file.tempPath(), image)) throw Error(path, "cannot write PNG");
  file.commit();
}

void encodeNavtechPixels(const PolarScan& scan, std::uint8_t* pixels) {
  const std::size_t width = static_cast<std::size_t>(scan.num_bins) + kNavtechMetadataColumns;
  for (int a = 0; a < scan.num_azimuths; ++a) {
    std::uint8_t* px = pixels + static_cast<std::size_t>(a) * width;
    writeInt64LE(px, scan.azimuth_time_us[a]);
    double turns = scan.azimuth_rad[a] / kTwoPi;
    turns -= std::floor(turns);
    const int encoder = static_cast<int>(std::lround(turns * kNavtechEncoderCountsPerTurn)) %
                        kNavtechEncoderCountsPerTurn;
    px[8] = static_cast<std::uint8_t>(encoder & 0xff);
    px[9] = static_cast<std::uint8_t>(encoder >> 8);
    px[10] = scan.valid[a] ? 255 : 0;
    std::memcpy(px + kNavtechMetadataColumns, scan.row(a), scan.num_bins);
  }
}

namespace detail {

PolarScan readRangeByAzimuthPng(const std::string& path, int bins, int azimuths,
                                const std::string& dataset) {
  const GrayImage image = readGrayPng(path, [&](const PngHeader& header) {
    if (header.height != static_cast<std::uint32_t>(bins) ||
        header.width != static_cast<std::uint32_t>(azimuths))
      throw Error(path, "image is " + std::to_string(header.height) + " x " +
                            std::to_string(header.width) + "; " + dataset + " polar scans are " +
                            std::to_string(bins) + " range rows x " + std::to_string(azimuths) +
                            " azimuth columns");
  });
  PolarScan scan;
  scan.num_azimuths = image.width;
  scan.num_bins = image.height;
  scan.intensity.resize(static_cast<std::size_t>(scan.num_azimuths) * scan.num_bins);
  for (int b = 0; b < image.height; ++b) {
    const std::uint8_t* px = image.row(b);
    for (int a = 0; a < image.width; ++a) scan.row(a)[b] = px[a];
  }
  return scan;
}

}  // namespace detail

}  // namespace cfear
