// Runs CFEAR radar odometry through the installed cfear::odometry alone (Eigen is its only
// dependency): a radar driving 1 m per scan down a 40 m x 24 m hall, its walls drawn into the
// polar scans here, must come out 1 m per scan.
#include <cfear/angles.h>
#include <cfear/odometry/radar_odometry.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#if __has_include(<opencv2/core.hpp>) || __has_include(<pcl/point_cloud.h>)
#error "OpenCV's or PCL's headers reached a cfear::odometry consumer"
#endif

namespace {

constexpr int kAzimuths = 400, kBins = 1000;
constexpr double kResolution_m = 0.0438, kHalfLength_m = 20, kHalfWidth_m = 12;

// The scan from (x, 0), heading +x: every azimuth sees the nearest wall of the hall.
cfear::PolarScan hallScan(double x_m, std::int64_t start_us) {
  cfear::PolarScan scan;
  scan.num_azimuths = kAzimuths;
  scan.num_bins = kBins;
  scan.range_resolution_m = kResolution_m;
  scan.intensity.assign(static_cast<std::size_t>(kAzimuths) * kBins, 0);
  for (int a = 0; a < kAzimuths; ++a) {
    const double azimuth = cfear::kTwoPi * a / kAzimuths;
    scan.azimuth_rad.push_back(azimuth);
    scan.azimuth_time_us.push_back(start_us + 625 * a);  // 4 Hz
    scan.valid.push_back(1);
    // Clockwise from the heading, as a Navtech turns: direction (cos, -sin).
    const double dx = std::cos(azimuth), dy = -std::sin(azimuth);
    double range = 1e9;
    if (dx > 1e-9) range = std::min(range, (kHalfLength_m - x_m) / dx);
    if (dx < -1e-9) range = std::min(range, (-kHalfLength_m - x_m) / dx);
    if (dy > 1e-9) range = std::min(range, kHalfWidth_m / dy);
    if (dy < -1e-9) range = std::min(range, -kHalfWidth_m / dy);
    const int bin = static_cast<int>(range / kResolution_m);
    for (int b = bin - 1; b <= bin + 1; ++b)
      if (b >= 0 && b < kBins) scan.row(a)[b] = 200;
  }
  scan.timestamp_us = cfear::midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

}  // namespace

int main() {
  cfear::OdometryConfig config = cfear::presetConfig("cfear-ctf-s10");
  config.motion_compensation = false;  // the scans are drawn as if taken at one instant
  cfear::RadarOdometry odometry(config);
  constexpr int kScans = 10;
  for (int k = 0; k < kScans; ++k) odometry.process(hallScan(-5.0 + k, 250000LL * k));
  const cfear::Se2 last = cfear::Se2::fromMatrix(odometry.trajectory().back().pose);
  std::printf("odometry consumer: %d scans, at (%.3f, %.3f) m, heading %.3f deg; driven (9, 0)\n",
              kScans, last.x_m, last.y_m, cfear::degreesFromRadians(last.yaw_rad));
  return std::hypot(last.x_m - 9.0, last.y_m) < 0.2 && std::abs(last.yaw_rad) < 0.01 ? 0 : 1;
}
