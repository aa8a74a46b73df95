#include "cfear/polar_scan.h"

#include <cmath>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/timestamp.h"

namespace cfear {

int PolarScan::firstBinAtRange(double min_range_m) const {
  if (!(range_resolution_m > 0.0)) return 0;
  const double b = std::ceil((min_range_m - range_offset_m) / range_resolution_m - 0.5);
  if (!(b > 0.0)) return 0;  // also NaN (validatePolarScan refuses such scans and ranges)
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

namespace {

// The azimuth angles of a sweep: each within [0, 2pi] (the MulRan reader puts the last at 2pi),
// increasing with the row but for the one wrap past 2pi, evenly enough (no step over 8 nominal
// steps of 2pi / N) and around the whole circle (missing at most those 8 steps). Degrees,
// shuffled rows or one turn as [0, 1) would otherwise register as a plausible wrong motion.
void validateAzimuthAngles(const PolarScan& scan, const std::string& source) {
  const std::vector<double>& angle = scan.azimuth_rad;
  const std::size_t rows = angle.size();
  const double nominal = kTwoPi / static_cast<double>(rows);
  // Three passes, so that each mistake is named as what it is: the range (degrees), the
  // order (shuffled rows), then the spacing and the coverage.
  for (std::size_t a = 0; a < rows; ++a)
    if (!(angle[a] >= 0 && angle[a] <= kTwoPi + 1e-9))
      throw Error(source, "azimuth " + std::to_string(a) + " has angle " +
                              std::to_string(angle[a]) +
                              " rad, outside [0, 2pi] (degrees given for radians?)");
  const auto step = [&](std::size_t a) {
    const double d = angle[a] - angle[a - 1];
    return d < -kPi ? d + kTwoPi : d;  // the wrap past 2pi
  };
  int wraps = 0;
  for (std::size_t a = 1; a < rows; ++a) {
    wraps += angle[a] - angle[a - 1] < -kPi;
    if (!(step(a) > 0) || wraps > 1)
      throw Error(source, "azimuth angles do not increase at row " + std::to_string(a) + " (" +
                              std::to_string(angle[a - 1]) + " then " + std::to_string(angle[a]) +
                              " rad): rows out of order?");
  }
  double span = 0;
  for (std::size_t a = 1; a < rows; ++a) {
    if (step(a) > 8 * nominal)
      throw Error(source, "azimuth angles jump by " + std::to_string(step(a)) + " rad at row " +
                              std::to_string(a) + ", over 8 steps of 2pi / " +
                              std::to_string(rows));
    span += step(a);
  }
  if (span > kTwoPi + 1e-9)
    throw Error(source, "the azimuth angles go round more than once (" + std::to_string(span) +
                            " rad): rows of two sweeps?");
  if (span + nominal < kTwoPi - 8 * nominal - 1e-9)
    throw Error(source, "the azimuth angles cover " + std::to_string(span + nominal) +
                            " rad, not the whole sweep of 2pi");
}

}  // namespace

void validatePolarScan(const PolarScan& scan, const std::string& source) {
  if (scan.num_azimuths <= 0 || scan.num_bins <= 0)
    throw Error(source, "empty scan (" + std::to_string(scan.num_azimuths) + " azimuths x " +
                            std::to_string(scan.num_bins) + " bins)");
  if (scan.num_azimuths > kMaxAzimuths || scan.num_bins > kMaxBins)
    throw Error(source, "scan of " + std::to_string(scan.num_azimuths) + " azimuths x " +
                            std::to_string(scan.num_bins) + " bins, over the limit of " +
                            std::to_string(kMaxAzimuths) + " x " + std::to_string(kMaxBins));
  const auto rows = static_cast<std::size_t>(scan.num_azimuths);
  if (scan.intensity.size() != rows * static_cast<std::size_t>(scan.num_bins) ||
      scan.azimuth_rad.size() != rows || scan.azimuth_time_us.size() != rows ||
      scan.valid.size() != rows)
    throw Error(source, "inconsistent scan: per-azimuth arrays do not match the dimensions");
  if (!(scan.range_resolution_m >= kMinRangeResolution_m &&
        scan.range_resolution_m <= kMaxRangeResolution_m))
    throw Error(source, "range resolution must be within [0.001, " +
                            std::to_string(static_cast<int>(kMaxRangeResolution_m)) + "] m");
  if (!(std::abs(scan.range_offset_m) <= kMaxRangeOffset_m))
    throw Error(source, "range offset must be within [-" +
                            std::to_string(static_cast<int>(kMaxRangeOffset_m)) + ", " +
                            std::to_string(static_cast<int>(kMaxRangeOffset_m)) + "] m");
  for (std::size_t a = 0; a < rows; ++a) {
    if (!isPlausibleTimestamp_us(scan.azimuth_time_us[a]))
      throw Error(source, "azimuth " + std::to_string(a) + " has timestamp " +
                              std::to_string(scan.azimuth_time_us[a]) +
                              " us, outside +-2^53 us (about 285 years around 1970)");
    if (a > 0 && scan.azimuth_time_us[a] <= scan.azimuth_time_us[a - 1])
      throw Error(source, "azimuth timestamps not strictly increasing at row " + std::to_string(a) +
                              " (" + std::to_string(scan.azimuth_time_us[a - 1]) + " then " +
                              std::to_string(scan.azimuth_time_us[a]) + ")");
  }
  // A spinning radar sweeps in under a second (4 Hz for the Navtech sensors): a minute is a
  // unit mistake or rows of several sweeps, and its motion compensation would be meaningless.
  const double sweep_s =
      1e-6 * (static_cast<double>(scan.azimuth_time_us.back()) - scan.azimuth_time_us.front());
  if (sweep_s > kMaxSweep_s)
    throw Error(source, "the azimuth timestamps span " + std::to_string(sweep_s) +
                            " s, over the 60 s a sweep can take (stamps in another unit?)");
  validateAzimuthAngles(scan, source);
  // The scan's own stamp lies within its sweep, give or take one sweep (a stamp in seconds or
  // nanoseconds, or another scan's, would move every point by the motion over the difference).
  const std::int64_t first = scan.azimuth_time_us.front(), last = scan.azimuth_time_us.back();
  const std::int64_t sweep = last - first + 1;
  if (!(scan.timestamp_us >= first - sweep && scan.timestamp_us <= last + sweep))
    throw Error(source, "scan timestamp " + std::to_string(scan.timestamp_us) +
                            " us lies outside its sweep (" + std::to_string(first) + " to " +
                            std::to_string(last) + " us)");
}

}  // namespace cfear
