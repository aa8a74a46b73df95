// Fuzzes the checks of a scan built from caller's arrays (what cfear.PolarScan and C++ users
// hand the core: validatePolarScan) and the kernels behind them: whatever validatePolarScan
// accepts, the k-strongest filter and the azimuth peaks must run without undefined behaviour
// (the build has UBSan) and give finite points, at most k per azimuth, within the scan's reach.
// The input is read as the scan's numbers: sizes, resolution, offset, stamps, angles, bins.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/features/azimuth_peaks.h"
#include "cfear/features/k_strongest.h"
#include "cfear/polar_scan.h"
#include "fuzz_support.h"

namespace {

// Takes bytes from the front of the input; zeros once it is used up.
struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  template <typename T>
  T take() {
    T v{};
    const std::size_t n = size < sizeof(T) ? size : sizeof(T);
    std::memcpy(&v, data, n);
    data += n, size -= n;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  cfear::PolarScan scan;
  scan.num_azimuths = in.take<std::uint8_t>() % 64;  // small: the checks, not the scale
  scan.num_bins = in.take<std::uint8_t>() % 128;
  scan.range_resolution_m = in.take<double>();
  scan.range_offset_m = in.take<double>();
  scan.timestamp_us = in.take<std::int64_t>();
  const bool regular = in.take<std::uint8_t>() & 1;  // evenly spaced, or every value given
  const std::int64_t t0 = in.take<std::int64_t>();
  const std::int32_t period = in.take<std::int32_t>();
  const double phase = in.take<double>();
  for (int a = 0; a < scan.num_azimuths; ++a) {
    if (regular) {
      scan.azimuth_time_us.push_back(static_cast<std::int64_t>(
          static_cast<std::uint64_t>(t0) + static_cast<std::uint64_t>(period) * a));
      scan.azimuth_rad.push_back(
          std::fmod(phase + cfear::kTwoPi * a / scan.num_azimuths, cfear::kTwoPi));
    } else {
      scan.azimuth_time_us.push_back(in.take<std::int64_t>());
      scan.azimuth_rad.push_back(in.take<double>());
    }
    scan.valid.push_back(1);
  }
  for (int i = 0; i < scan.num_azimuths * scan.num_bins; ++i)
    scan.intensity.push_back(in.take<std::uint8_t>());
  cfear::KStrongestParams filter;
  filter.k = in.take<std::uint8_t>() % 20;
  filter.z_min = in.take<std::uint8_t>();
  filter.min_distance_m = in.take<std::uint8_t>() / 10.0;
  try {
    cfear::validatePolarScan(scan, "fuzz");
  } catch (const cfear::Error&) {
    return 0;
  }
  cfear::RadarPoints points;
  try {
    cfear::kStrongestPoints(scan, filter, points);
  } catch (const cfear::Error&) {
    if (filter.k >= 1) cfear::fuzz::fail("a valid scan and filter were refused");
    return 0;
  }
  const double reach = scan.binRange_m(scan.num_bins) + std::abs(scan.range_offset_m);
  if (points.size() > static_cast<std::size_t>(filter.k) * scan.num_azimuths)
    cfear::fuzz::fail("more than k points per azimuth");
  for (const cfear::RadarPoint& p : points)
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.time_offset_s) ||
        std::hypot(p.x_m, p.y_m) > reach * 1.001 + 1e-3)
      cfear::fuzz::fail("a point that is not finite or beyond the scan's reach");
  cfear::AzimuthPeakScratch scratch;
  cfear::azimuthPeaks(scan, {}, points, scratch);
  for (const cfear::RadarPoint& p : points)
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m))
      cfear::fuzz::fail("an azimuth peak that is not finite");
  return 0;
}
