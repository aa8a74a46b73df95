#include <unordered_map>

#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

using detail::failAt;

std::vector<OxfordOdometryRow> readOxfordRadarOdometry(const std::string& csv_path) {
  const auto lines = detail::readLines(csv_path, "Oxford radar odometry file");
  if (lines.empty()) throw Error(csv_path, "empty file (expected a header line)");
  if (lines[0].rfind("source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw", 0) != 0)
    throw Error(csv_path, "unexpected header (expected Oxford's radar_odometry.csv columns)");
  std::vector<OxfordOdometryRow> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto f = detail::splitFields(lines[i], ',');
    if (f.size() != 10)
      failAt(csv_path, i, "expected 10 fields, found " + std::to_string(f.size()));
    OxfordOdometryRow r;
    double* values[] = {&r.x, &r.y, &r.z, &r.roll, &r.pitch, &r.yaw};
    bool ok = detail::parseTimestamp_us(f[0], r.source_timestamp_us) &&
              detail::parseTimestamp_us(f[1], r.destination_timestamp_us) &&
              detail::parseTimestamp_us(f[8], r.source_radar_timestamp_us) &&
              detail::parseTimestamp_us(f[9], r.destination_radar_timestamp_us);
    for (int k = 0; k < 6 && ok; ++k) ok = detail::parseFiniteDouble(f[2 + k], *values[k]);
    if (!ok)
      failAt(csv_path, i, "a field is not a number, not finite, or a timestamp out of range");
    rows.push_back(r);
  }
  return rows;
}

Trajectory chainOxfordRadarOdometry(const std::vector<OxfordOdometryRow>& rows,
                                    const std::vector<std::int64_t>& scan_radar_stamps_us,
                                    const std::string& csv_path) {
  std::unordered_map<std::int64_t, const OxfordOdometryRow*> by_source;
  for (const auto& r : rows) by_source[r.source_radar_timestamp_us] = &r;
  Trajectory poses;
  if (scan_radar_stamps_us.empty()) return poses;
  poses.resize(scan_radar_stamps_us.size());
  poses[0].timestamp_us = scan_radar_stamps_us[0];
  for (std::size_t i = 1; i < scan_radar_stamps_us.size(); ++i) {
    const auto it = by_source.find(scan_radar_stamps_us[i]);
    if (it == by_source.end() ||
        it->second->destination_radar_timestamp_us != scan_radar_stamps_us[i - 1])
      throw Error(csv_path, "no ground-truth row from scan " +
                                std::to_string(scan_radar_stamps_us[i - 1]) + " to scan " +
                                std::to_string(scan_radar_stamps_us[i]));
    const OxfordOdometryRow& r = *it->second;
    poses[i].pose = poses[i - 1].pose * poseFromXyzRpy(r.x, r.y, r.z, r.roll, r.pitch, r.yaw);
    poses[i].timestamp_us = r.source_timestamp_us;
    if (i == 1) poses[0].timestamp_us = r.destination_timestamp_us;
  }
  // With a single scan no row names its mid-sweep time; keep the file-name stamp then.
  return poses;
}

}  // namespace cfear
