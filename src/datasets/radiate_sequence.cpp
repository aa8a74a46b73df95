// RADIATE (Heriot-Watt): Navtech_Polar/NNNNNN.png named by frame number, and Navtech_Polar.txt
// listing "Frame: NNNNNN Time: <s>.<ns>" per scan. The GPS/IMU records are not read: they are
// not radar-odometry ground truth (in the sample sequence they do not even overlap the scans).
#include <cmath>

#include "cfear/angles.h"
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "cfear/timestamp.h"
#include "datasets/sequence_detail.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

namespace {

constexpr std::int64_t kNsPerS = 1000000000;

std::vector<std::string> whitespaceTokens(const std::string& line) {
  std::vector<std::string> tokens;
  std::size_t pos = 0;
  while ((pos = line.find_first_not_of(" \t", pos)) != std::string::npos) {
    const std::size_t end = line.find_first_of(" \t", pos);
    tokens.push_back(line.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
    pos = end;
  }
  return tokens;
}

bool allDigits(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

class RadiateSequence : public ScanSequence {
 public:
  RadiateSequence(const std::string& folder, const SequenceOptions& options)
      : ScanSequence(DatasetKind::kRadiate, folder), options_(options) {
    const std::string list_path = folder + "/Navtech_Polar.txt";
    const auto lines = detail::readLines(list_path, "RADIATE Navtech_Polar.txt");
    std::string previous_time_text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto tokens = whitespaceTokens(lines[i]);
      if (tokens.empty()) continue;
      if (tokens.size() != 4 || tokens[0] != "Frame:" || tokens[2] != "Time:")
        detail::failAt(list_path, i, "expected 'Frame: <number> Time: <seconds>.<nanoseconds>'");
      const std::string& frame = tokens[1];
      const std::string& time_text = tokens[3];
      if (!allDigits(frame)) detail::failAt(list_path, i, "'" + frame + "' is not a frame number");
      std::int64_t time_ns = 0;
      if (!parseRadiateTime_ns(time_text, time_ns))
        detail::failAt(list_path, i, "'" + time_text + "' is not a time <seconds>.<nanoseconds>");
      if (!frame_time_ns_.empty() && time_ns <= frame_time_ns_.back())
        detail::failAt(
            list_path, i,
            std::string(time_ns == frame_time_ns_.back() ? "duplicate" : "non-monotonic") +
                " time " + time_text + " for frame " + frame + " (previous " + previous_time_text +
                ", frame " + entries_.back().name + ")");
      const std::string path = folder + "/Navtech_Polar/" + frame + ".png";
      if (!detail::isFile(path))
        detail::failAt(
            list_path, i,
            "frame " + frame + " is listed but Navtech_Polar/" + frame + ".png is missing");
      // Floor to whole microseconds, as the azimuth times are (times are positive here).
      entries_.push_back({path, frame, time_ns / 1000});
      frame_time_ns_.push_back(time_ns);
      previous_time_text = time_text;
    }
  }

  PolarScan read(std::size_t i) const override {
    return decodeRadiatePolarPng(entry(i).path, frame_time_ns_.at(i), options_.range_resolution_m);
  }

 private:
  SequenceOptions options_;
  std::vector<std::int64_t> frame_time_ns_;
};

}  // namespace

bool parseRadiateTime_ns(const std::string& text, std::int64_t& time_ns) {
  const std::size_t dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) return false;
  const std::string seconds = text.substr(0, dot), fraction = text.substr(dot + 1);
  if (!allDigits(seconds) || !allDigits(fraction) || fraction.size() > 9) return false;
  // Whole seconds of the +-2^62 ns range: stop before the multiplication could overflow.
  constexpr std::int64_t kMaxSeconds = kMaxAbsTimestamp_ns / kNsPerS;
  std::int64_t s = 0;
  for (const char c : seconds) {
    s = s * 10 + (c - '0');
    if (s > kMaxSeconds) return false;
  }
  std::int64_t ns = 0;
  for (const char c : fraction) ns = ns * 10 + (c - '0');  // at most 9 digits: < 1e9
  if (s == kMaxSeconds && ns > kMaxAbsTimestamp_ns - kMaxSeconds * kNsPerS) return false;
  time_ns = s * kNsPerS + ns;
  return true;
}

std::vector<std::int64_t> radiateAzimuthTimes_us(std::int64_t frame_time_ns) {
  // The frame time is taken as the end of the sweep: the file carries no azimuth stamps, and a
  // host can stamp a scan only once its last azimuth has arrived (the SDK also pairs a radar
  // frame with the lidar and camera frames 0.25 s before it, config.yaml "sync"). A constant
  // offset would not change the relative motion between scans, only when each pose is stamped.
  const double azimuth_period_us = kNominalSweep_s * 1e6 / kRadiateAzimuths;  // 625 us
  const std::int64_t last_us = frame_time_ns / 1000;
  std::vector<std::int64_t> times;
  times.reserve(kRadiateAzimuths);
  for (int a = 0; a < kRadiateAzimuths; ++a)
    times.push_back(last_us - std::llround((kRadiateAzimuths - 1 - a) * azimuth_period_us));
  return times;
}

PolarScan decodeRadiatePolarPng(const std::string& path, std::int64_t frame_time_ns,
                                double resolution_override_m) {
  PolarScan scan = detail::readRangeByAzimuthPng(path, kRadiateBins, kRadiateAzimuths, "RADIATE");
  const auto slash = path.find_last_of('/');
  const std::string file = path.substr(slash == std::string::npos ? 0 : slash + 1);
  scan.name = file.substr(0, file.rfind('.'));
  // Evenly spaced, clockwise seen from above (the CTS350-X spins like Oxford's), column 0 at
  // the vehicle's forward axis, each column at the centre of its 0.9 degree sector: projected
  // so, the scans match the SDK's own Navtech_Cartesian images of these frames best
  // (correlation 0.90 for 2 pi (a + 0.5) / 400, 0.85 for 2 pi a / 400, 0.82 for 2 pi (a + 1) /
  // 400, at most 0.23 counter-clockwise), and its README puts "index 0" at "0 degrees". This is
  // Oxford's radar frame (x forward, y right): positive yaw turns right.
  for (int a = 0; a < scan.num_azimuths; ++a)
    scan.azimuth_rad.push_back(kTwoPi * (a + 0.5) / scan.num_azimuths);
  scan.azimuth_time_us = radiateAzimuthTimes_us(frame_time_ns);
  scan.valid.assign(scan.num_azimuths, 1);
  scan.range_resolution_m =
      resolution_override_m > 0 ? resolution_override_m : kRadiateResolution_m;
  scan.spin = SpinDirection::kClockwise;
  scan.sensor = "CTS350-X";
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  validatePolarScan(scan, path);
  return scan;
}

std::unique_ptr<ScanSequence> openRadiateSequence(const std::string& folder,
                                                  const SequenceOptions& options) {
  return std::make_unique<RadiateSequence>(folder, options);
}

}  // namespace cfear
