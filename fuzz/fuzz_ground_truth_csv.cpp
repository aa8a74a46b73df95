// Fuzzes the three ground-truth readers (Oxford radar_odometry.csv, Boreas radar_poses.csv,
// MulRan global_pose.csv) on the same input: each refuses a file of another dataset on its
// first line, so trying all three costs little and needs no selector byte (the real files are
// seeds as they are). What a reader accepts then goes to the function that consumes it, with
// scan times taken from the file itself, because the arithmetic on the parsed values (chaining,
// lookup by time, interpolation between rows) is where parsed extremes do harm.
#include <cstdint>
#include <vector>

#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "fuzz_support.h"

namespace {

constexpr std::size_t kMaxScans = 256;  // bounds the consumers' work on long inputs

void oxford(const std::string& path) {
  const auto rows = cfear::readOxfordRadarOdometry(path);
  if (rows.empty()) return;
  // The scans the rows chain: the first row's destination, then every row's source.
  std::vector<std::int64_t> stamps{rows.front().destination_radar_timestamp_us};
  for (std::size_t i = 0; i < rows.size() && stamps.size() < kMaxScans; ++i)
    stamps.push_back(rows[i].source_radar_timestamp_us);
  cfear::chainOxfordRadarOdometry(rows, stamps, path);
}

void boreas(const std::string& path) {
  const auto rows = cfear::readBoreasRadarPoses(path);
  std::vector<std::int64_t> stamps;
  for (std::size_t i = 0; i < rows.size() && stamps.size() < kMaxScans; ++i)
    stamps.push_back(rows[i].gps_time_us);
  cfear::boreasPlanarTrajectory(rows, stamps, path);
}

void mulran(const std::string& path) {
  const auto rows = cfear::readMulranGlobalPose(path);
  // Every row's time (taken as it is) and the midpoint to the next (interpolated). The midpoint
  // is computed in unsigned arithmetic: the rows increase, so b - a fits in 64 unsigned bits.
  std::vector<std::int64_t> times;
  for (std::size_t i = 0; i < rows.size() && times.size() < kMaxScans; ++i) {
    times.push_back(rows[i].t_ns);
    if (i + 1 < rows.size()) {
      const std::uint64_t half = (static_cast<std::uint64_t>(rows[i + 1].t_ns) -
                                  static_cast<std::uint64_t>(rows[i].t_ns)) /
                                 2;
      if (half > 0) times.push_back(static_cast<std::int64_t>(rows[i].t_ns + half));
    }
  }
  cfear::mulranPlanarTrajectory(rows, times, path);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cfear::fuzz::writeInputFile(data, size, "ground_truth.csv");
  for (void (*reader)(const std::string&) : {oxford, boreas, mulran}) {
    try {
      reader(path);
    } catch (const cfear::Error&) {
      // A refused file (or a scan without ground truth): expected.
    }
  }
  return 0;
}
