#pragma once
// One 360-degree sweep of a spinning FMCW radar, as the sensor delivers it.
//
// Scan timestamp convention (used by every reader, writer, trajectory and tool):
//   PolarScan::timestamp_us is the middle of the sweep, (t_first + t_last) / 2 of the
//   azimuth timestamps rounded half up, in microseconds since the UNIX epoch. This is exactly the
//   `source_timestamp` that Oxford's radar_odometry.csv gives for a scan (checked on
//   the real files), and the instant to which motion compensation refers the scan.
//   Datasets name their files differently (Oxford: first azimuth, Boreas: azimuth 199,
//   MulRan: last azimuth, in ns); that stamp is kept verbatim in `name`.
#include <cstdint>
#include <string>
#include <vector>

namespace cfear {

// Direction of increasing azimuth index, seen from above with z up.
enum class SpinDirection { kClockwise, kCounterClockwise };

struct PolarScan {
  int num_azimuths = 0;
  int num_bins = 0;
  std::vector<std::uint8_t> intensity;        // row-major: num_azimuths rows x num_bins range bins
  std::vector<double> azimuth_rad;            // angle of each row, [0, 2pi), from the encoder
  std::vector<std::int64_t> azimuth_time_us;  // acquisition time of each row
  std::vector<std::uint8_t> valid;            // 1 = measured, 0 = interpolated by the sensor
  double range_resolution_m = 0.0;            // metres per range bin
  double range_offset_m = 0.0;                // added to every range (pyboreas: -0.31 m for Boreas)
  SpinDirection spin = SpinDirection::kClockwise;
  std::int64_t timestamp_us = 0;  // mid-sweep, see the convention above
  std::string name;               // the dataset's own name for the scan (file stem)
  std::string sensor;             // e.g. "CTS350-X"

  const std::uint8_t* row(int azimuth) const {
    return intensity.data() + static_cast<std::size_t>(azimuth) * num_bins;
  }
  std::uint8_t* row(int azimuth) {
    return intensity.data() + static_cast<std::size_t>(azimuth) * num_bins;
  }
  // Range of the centre of a bin, as CFEAR takes it: res * (b + 0.5) + offset.
  double binRange_m(int bin) const { return range_resolution_m * (bin + 0.5) + range_offset_m; }
  // First bin whose centre lies at or beyond `min_range_m`.
  int firstBinAtRange(double min_range_m) const;
  // Time from first to last azimuth plus one azimuth period: the full sweep.
  double sweepDuration_s() const;
  // Signed time of an azimuth relative to timestamp_us, in seconds.
  double azimuthTimeOffset_s(int azimuth) const {
    return 1e-6 * static_cast<double>(azimuth_time_us[azimuth] - timestamp_us);
  }
};

// Mid-sweep timestamp of a sweep from its azimuth times (the convention above).
std::int64_t midSweepTimestamp(const std::vector<std::int64_t>& azimuth_time_us);

// What a scan may hold: larger is a corrupt header or a wrong argument, not a radar.
constexpr int kMaxAzimuths = 1 << 16, kMaxBins = 1 << 16;
constexpr double kMinRangeResolution_m = 0.001, kMaxRangeResolution_m = 100.0;
constexpr double kMaxRangeOffset_m = 1000.0;
constexpr double kMaxSweep_s = 60.0;  // first to last azimuth

// Throws cfear::Error (naming `source`) unless the scan is internally consistent: sizes agree
// and within the limits above, resolution in [1 mm, 100 m], offset finite within 1 km, azimuth
// timestamps within +-2^53 us and strictly increasing, the scan's timestamp within its sweep,
// angles within [0, 2pi] increasing (one wrap) evenly around the whole circle.
void validatePolarScan(const PolarScan& scan, const std::string& source);

}  // namespace cfear
