// MulRan's two scan files: polar PNGs without metadata and the raw "ray" CSV.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cfear/angles.h"
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "datasets/sequence_detail.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

namespace {

std::string stemOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto start = slash == std::string::npos ? 0 : slash + 1;
  const auto dot = path.find_last_of('.');
  return path.substr(start,
                     dot == std::string::npos || dot < start ? std::string::npos : dot - start);
}

void applyMulranSensor(PolarScan& scan, double resolution_override_m) {
  scan.range_resolution_m = resolution_override_m > 0 ? resolution_override_m : kMulranResolution_m;
  scan.spin = SpinDirection::kCounterClockwise;
  scan.sensor = "CIR204-H";
  scan.valid.assign(scan.num_azimuths, 1);
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
}

}  // namespace

std::vector<std::int64_t> mulranAzimuthTimes_us(std::int64_t last_azimuth_ns) {
  const double azimuth_period_us = kNominalSweep_s * 1e6 / kMulranAzimuths;
  const std::int64_t last_us = last_azimuth_ns / 1000;
  std::vector<std::int64_t> times;
  for (int a = 0; a < kMulranAzimuths; ++a)
    times.push_back(last_us - std::llround((kMulranAzimuths - 1 - a) * azimuth_period_us));
  return times;
}

std::int64_t mulranScanTimestamp_us(std::int64_t last_azimuth_ns) {
  return midSweepTimestamp(mulranAzimuthTimes_us(last_azimuth_ns));
}

PolarScan decodeMulranPolarPng(const std::string& path, double resolution_override_m) {
  std::int64_t last_azimuth_ns = 0;
  const std::string stem = stemOf(path);
  if (!detail::parseTimestamp_ns(stem, last_azimuth_ns) || last_azimuth_ns <= 0)
    throw Error(path, "MulRan scan files must be named by their timestamp in ns");
  PolarScan scan = detail::readRangeByAzimuthPng(path, kMulranBins, kMulranAzimuths, "MulRan");
  scan.name = stem;
  scan.azimuth_time_us = mulranAzimuthTimes_us(last_azimuth_ns);
  for (int a = 0; a < scan.num_azimuths; ++a)
    scan.azimuth_rad.push_back(kTwoPi * (a + 1) / scan.num_azimuths);
  applyMulranSensor(scan, resolution_override_m);
  validatePolarScan(scan, path);
  return scan;
}

PolarScan readMulranRayCsv(const std::string& path, double resolution_override_m) {
  const auto lines = detail::readLines(path, "MulRan ray CSV");
  PolarScan scan;
  scan.name = stemOf(path);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const char* p = lines[i].c_str();
    char* end = nullptr;
    errno = 0;
    const long long t_ns = std::strtoll(p, &end, 10);
    if (end == p || *end != ',') detail::failAt(path, i, "first field is not a timestamp in ns");
    p = end + 1;
    std::strtod(p, &end);  // angle in degrees: the encoder below is the exact value
    if (end == p || *end != ',') detail::failAt(path, i, "second field is not an angle in degrees");
    p = end + 1;
    const long encoder = std::strtol(p, &end, 10);
    if (end == p || *end != ',' || encoder < 0 || encoder > kNavtechEncoderCountsPerTurn)
      detail::failAt(path, i, "third field is not an encoder count in 0..5600");
    p = end + 1;
    std::strtol(p, &end, 10);  // sensor counter: not needed
    if (end == p || *end != ',') detail::failAt(path, i, "fourth field is not a counter");
    p = end + 1;
    std::vector<std::uint8_t> bins;
    bins.reserve(kMulranBins);
    while (true) {
      const long v = std::strtol(p, &end, 10);
      if (end == p || v < 0 || v > 255)
        detail::failAt(path, i, "intensity " + std::to_string(bins.size()) + " is not in 0..255");
      bins.push_back(static_cast<std::uint8_t>(v));
      while (*end == ' ' || *end == '\r') ++end;
      if (*end == '\0') break;
      if (*end != ',') detail::failAt(path, i, "unexpected character in intensities");
      p = end + 1;
      if (*p == '\0') break;  // trailing comma
    }
    if (static_cast<int>(bins.size()) != kMulranBins)
      detail::failAt(path, i, "expected 3360 intensities, found " + std::to_string(bins.size()));
    scan.intensity.insert(scan.intensity.end(), bins.begin(), bins.end());
    scan.azimuth_rad.push_back(kTwoPi * (encoder % kNavtechEncoderCountsPerTurn) /
                               kNavtechEncoderCountsPerTurn);
    scan.azimuth_time_us.push_back(t_ns / 1000);
    ++scan.num_azimuths;
  }
  if (scan.num_azimuths != kMulranAzimuths)
    throw Error(path, "expected 400 azimuth lines, found " + std::to_string(scan.num_azimuths));
  scan.num_bins = kMulranBins;
  applyMulranSensor(scan, resolution_override_m);
  validatePolarScan(scan, path);
  return scan;
}

}  // namespace cfear
