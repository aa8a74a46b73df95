#include "cfear/polar_scan.h"

#include <cmath>

#include "cfear/error.h"
#include "cfear/timestamp.h"

namespace cfear {

int PolarScan::firstBinAtRange(double min_range_m) const {
  if (range_resolution_m <= 0.0) return 0;
  const double b = std::ceil((min_range_m - range_offset_m) / range_resolution_m - 0.5);
  if (b <= 0.0) return 0;
  return b >= num_bins ? num_bins : static_cast<int>(b);
}

double PolarScan::sweepDuration_s() const {
  if (num_azimuths < 2) return 0.0;
  const double first_to_last =
      1e-6 * static_cast<double>(azimuth_time_us.back() - azimuth_time_us.front());
  return first_to_last * num_azimuths / (num_azimuths - 1);
}

std::int64_t midSweepTimestamp(const std::vector<std::int64_t>& azimuth_time_us) {
  if (azimuth_time_us.empty()) return 0;
  const std::int64_t first = azimuth_time_us.front(), last = azimuth_time_us.back();
  if (last <= first) return first;  // refused later by validatePolarScan
  // Halves round up, as Oxford's ground truth does (checked on all 11 real scans). All in
  // unsigned (modular) arithmetic, so stamps near the int64 limits cannot overflow; the result
  // lies between first and last, so it converts back exactly.
  const std::uint64_t span = static_cast<std::uint64_t>(last) - static_cast<std::uint64_t>(first);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(first) + span / 2 + span % 2);
}

void validatePolarScan(const PolarScan& scan, const std::string& source) {
  if (scan.num_azimuths <= 0 || scan.num_bins <= 0)
    throw Error(source, "empty scan (" + std::to_string(scan.num_azimuths) + " azimuths x " +
                            std::to_string(scan.num_bins) + " bins)");
  const auto rows = static_cast<std::size_t>(scan.num_azimuths);
  if (scan.intensity.size() != rows * static_cast<std::size_t>(scan.num_bins) ||
      scan.azimuth_rad.size() != rows || scan.azimuth_time_us.size() != rows ||
      scan.valid.size() != rows)
    throw Error(source, "inconsistent scan: per-azimuth arrays do not match the dimensions");
  if (!(scan.range_resolution_m > 0.0) || !std::isfinite(scan.range_resolution_m))
    throw Error(source, "range resolution must be positive");
  for (std::size_t a = 0; a < rows; ++a) {
    if (!isPlausibleTimestamp_us(scan.azimuth_time_us[a]))
      throw Error(source, "azimuth " + std::to_string(a) + " has timestamp " +
                              std::to_string(scan.azimuth_time_us[a]) +
                              " us, outside +-2^53 us (about 285 years around 1970)");
    if (!std::isfinite(scan.azimuth_rad[a]))
      throw Error(source, "azimuth " + std::to_string(a) + " has a non-finite angle");
    if (a > 0 && scan.azimuth_time_us[a] <= scan.azimuth_time_us[a - 1])
      throw Error(source, "azimuth timestamps not strictly increasing at row " + std::to_string(a) +
                              " (" + std::to_string(scan.azimuth_time_us[a - 1]) + " then " +
                              std::to_string(scan.azimuth_time_us[a]) + ")");
  }
}

}  // namespace cfear
