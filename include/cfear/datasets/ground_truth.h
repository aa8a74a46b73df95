#pragma once
// Ground-truth files of the three datasets, turned into one pose per scan
// (T_first_scan, planar for Boreas and MulRan) matched to the scans by timestamp.
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/pose.h"

namespace cfear {

// ---- Oxford: gt/radar_odometry.csv, one row per consecutive pair of scans. ----
struct OxfordOdometryRow {
  std::int64_t source_timestamp_us = 0;       // mid-sweep time of the later scan
  std::int64_t destination_timestamp_us = 0;  // mid-sweep time of the earlier scan
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
  std::int64_t source_radar_timestamp_us = 0;       // file name of the later scan
  std::int64_t destination_radar_timestamp_us = 0;  // file name of the earlier scan
};
std::vector<OxfordOdometryRow> readOxfordRadarOdometry(const std::string& csv_path);
// Chains rows into absolute poses, abs_i = abs_{i-1} * T(x, y, z, roll, pitch, yaw), for the
// scans named by `scan_radar_stamps_us` (file names, in order). Scan i > 0 needs the row with
// source = scan i and destination = scan i-1; a missing row throws cfear::Error. Pose
// timestamps are the rows' source/destination timestamps, i.e. mid-sweep.
Trajectory chainOxfordRadarOdometry(const std::vector<OxfordOdometryRow>& rows,
                                    const std::vector<std::int64_t>& scan_radar_stamps_us,
                                    const std::string& csv_path);

// ---- Boreas: applanix/radar_poses.csv, one row per radar scan (GPSTime = file name). ----
struct BoreasPoseRow {
  std::int64_t gps_time_us = 0;
  double easting = 0, northing = 0, altitude = 0, roll = 0, pitch = 0, heading = 0;
};
std::vector<BoreasPoseRow> readBoreasRadarPoses(const std::string& csv_path);
// T_enu_radar as pyboreas builds it (its yawPitchRollToRot with passive elementary
// rotations): C = (Rz(heading) Ry(pitch) Rx(roll))^T.
Eigen::Matrix4d boreasEnuPose(const BoreasPoseRow& row);
// Se2 poses of the scans relative to the first scan: T_0^-1 T_k projected to (x, y, yaw).
// Every scan stamp must have a row with exactly that GPSTime.
Trajectory boreasPlanarTrajectory(const std::vector<BoreasPoseRow>& rows,
                                  const std::vector<std::int64_t>& scan_stamps_us,
                                  const std::string& csv_path);

// ---- MulRan: global_pose.csv, "t_ns, 12 values of a row-major 3x4 pose" at INS rate. ----
struct MulranPoseRow {
  std::int64_t t_ns = 0;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};
std::vector<MulranPoseRow> readMulranGlobalPose(const std::string& csv_path);
// Se2 poses at the given times (ns), interpolated linearly in (x, y) and yaw between the
// bracketing rows, relative to the first; a time outside the file's span throws.
Trajectory mulranPlanarTrajectory(const std::vector<MulranPoseRow>& rows,
                                  const std::vector<std::int64_t>& scan_times_ns,
                                  const std::string& csv_path);

}  // namespace cfear
