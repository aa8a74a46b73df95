// Fuzzes the trajectory readers of every format and checks the round trip: whatever
// readTrajectory accepts, writeTrajectory must write and readTrajectory must read back to the
// same poses. The input is read as KITTI, TUM and Boreas in turn (a file of another format is
// refused on its first line, so no selector byte is needed and real files are seeds as they
// are); detectTrajectoryFormat, the fourth reader, looks at it first.
//
// What "the same" means follows the writer (trajectory_io.h): it prints %.17g, which reads back
// to the same double, and timestamps as whole microseconds (TUM: seconds with 6 decimals).
//   timestamps: equal, in every format;
//   KITTI: the 12 numbers are written as read, so the poses must be equal bit for bit;
//   TUM: the translation is exact, the rotation goes through a quaternion and back, a few ulp;
//   Boreas: the file holds the inverse pose, so reading and writing each invert a 4x4 matrix;
//   for TUM and Boreas every entry must agree to 1e-9 of the pose's largest entry (at least 1),
//   far above the rounding of a rigid pose and far below any real disagreement.
// A read pose that is not finite is a finding too: the reader promises to refuse non-finite
// values, and the writer would print "nan", which no reader reads back.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cfear/error.h"
#include "cfear/io/trajectory_io.h"
#include "fuzz_support.h"

namespace {

using cfear::Trajectory;
using cfear::TrajectoryFormat;

std::string describe(const Eigen::Matrix4d& pose) {
  std::string s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%s%.17g", r + c ? " " : "", pose(r, c));
      s += buffer;
    }
  return s;
}

void roundTrip(const Trajectory& first, TrajectoryFormat format) {
  // A file without a pose line reads as no poses, which the writer refuses to write ("no
  // poses: not written": an empty file is what an interrupted write leaves), so there is
  // nothing to round-trip.
  if (first.empty()) return;
  const std::string name = cfear::trajectoryFormatName(format);
  for (std::size_t i = 0; i < first.size(); ++i)
    if (!first[i].pose.allFinite())
      cfear::fuzz::fail(name + " reader accepted a file giving a non-finite pose " +
                        std::to_string(i) + ": " + describe(first[i].pose));

  const std::string copy =
      cfear::fuzz::scratchPath("roundtrip" + cfear::trajectoryFileSuffix(format));
  Trajectory second;
  try {
    cfear::writeTrajectory(copy, first, format);
    second = cfear::readTrajectory(copy, format);
  } catch (const cfear::Error& e) {
    cfear::fuzz::fail(name + " reader refuses what the writer wrote: " + e.what());
  }
  if (second.size() != first.size())
    cfear::fuzz::fail(name + " round trip: " + std::to_string(first.size()) + " poses became " +
                      std::to_string(second.size()));
  for (std::size_t i = 0; i < first.size(); ++i) {
    const std::string pose = name + " round trip, pose " + std::to_string(i) + ": ";
    if (second[i].timestamp_us != first[i].timestamp_us)
      cfear::fuzz::fail(pose + "timestamp " + std::to_string(first[i].timestamp_us) + " became " +
                        std::to_string(second[i].timestamp_us));
    const double scale = std::max(1.0, first[i].pose.cwiseAbs().maxCoeff());
    const double tolerance = format == TrajectoryFormat::kKitti ? 0.0 : 1e-9 * scale;
    if (!((second[i].pose - first[i].pose).cwiseAbs().maxCoeff() <= tolerance))
      cfear::fuzz::fail(pose + describe(first[i].pose) + " became " + describe(second[i].pose));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cfear::fuzz::writeInputFile(data, size, "trajectory.txt");
  try {
    cfear::detectTrajectoryFormat(path);
  } catch (const cfear::Error&) {
    // Not a trajectory of a known format: expected.
  }
  for (const TrajectoryFormat format :
       {TrajectoryFormat::kKitti, TrajectoryFormat::kTum, TrajectoryFormat::kBoreas}) {
    Trajectory first;
    try {
      first = cfear::readTrajectory(path, format);
    } catch (const cfear::Error&) {
      continue;  // refused in this format: expected
    }
    roundTrip(first, format);
  }
  return 0;
}
