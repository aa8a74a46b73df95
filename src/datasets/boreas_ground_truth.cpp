#include <algorithm>

#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

using detail::failAt;

std::vector<BoreasPoseRow> readBoreasRadarPoses(const std::string& csv_path) {
  const auto lines = detail::readLines(csv_path, "Boreas radar pose file");
  if (lines.empty() || lines[0].rfind("GPSTime,easting,northing,altitude", 0) != 0)
    throw Error(csv_path, "unexpected header (expected Boreas' applanix radar_poses.csv columns)");
  std::vector<BoreasPoseRow> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto f = detail::splitFields(lines[i], ',');
    if (f.size() < 10) failAt(csv_path, i, "expected 13 fields, found " + std::to_string(f.size()));
    BoreasPoseRow r;
    bool ok = detail::parseTimestamp_us(f[0], r.gps_time_us);
    double* values[] = {&r.easting, &r.northing, &r.altitude};
    for (int k = 0; k < 3 && ok; ++k) ok = detail::parseFiniteDouble(f[1 + k], *values[k]);
    ok = ok && detail::parseFiniteDouble(f[7], r.roll) &&
         detail::parseFiniteDouble(f[8], r.pitch) && detail::parseFiniteDouble(f[9], r.heading);
    if (!ok)
      failAt(csv_path, i, "a field is not a number, not finite, or a timestamp out of range");
    if (!rows.empty() && r.gps_time_us <= rows.back().gps_time_us)
      failAt(csv_path, i,
             "GPSTime " + std::to_string(r.gps_time_us) + " does not increase (previous " +
                 std::to_string(rows.back().gps_time_us) + ")");
    rows.push_back(r);
  }
  return rows;
}

Eigen::Matrix4d boreasEnuPose(const BoreasPoseRow& r) {
  Eigen::Matrix4d T = poseFromXyzRpy(0, 0, 0, r.roll, r.pitch, r.heading);
  T.topLeftCorner<3, 3>().transposeInPlace();
  T(0, 3) = r.easting;
  T(1, 3) = r.northing;
  T(2, 3) = r.altitude;
  return T;
}

Trajectory boreasPlanarTrajectory(const std::vector<BoreasPoseRow>& rows,
                                  const std::vector<std::int64_t>& scan_stamps_us,
                                  const std::string& csv_path) {
  Trajectory poses;
  Eigen::Matrix4d first_inv = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < scan_stamps_us.size(); ++i) {
    const auto it =
        std::lower_bound(rows.begin(), rows.end(), scan_stamps_us[i],
                         [](const BoreasPoseRow& r, std::int64_t t) { return r.gps_time_us < t; });
    if (it == rows.end() || it->gps_time_us != scan_stamps_us[i])
      throw Error(csv_path, "no pose for radar scan " + std::to_string(scan_stamps_us[i]));
    const Eigen::Matrix4d T = boreasEnuPose(*it);
    if (i == 0) first_inv = rigidInverse(T);
    poses.push_back({it->gps_time_us, first_inv * T});
  }
  return planarized(poses);
}

}  // namespace cfear
