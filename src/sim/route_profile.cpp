#include "cfear/sim/route_profile.h"

#include <Eigen/SVD>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfear/datasets/ground_truth.h"
#include "cfear/enum_names.h"
#include "cfear/error.h"
#include "cfear/io/input_file.h"
#include "cfear/io/trajectory_io.h"

namespace cfear::sim {

namespace {

const char* kRouteKinds =
    "expected Oxford's radar_odometry.csv, Boreas' radar_poses.csv, KITTI poses (12 numbers a "
    "line) or the Boreas benchmark format (a timestamp and 12 numbers)";

// A route of fewer than two poses has no motion to replay.
void requireTwoPoses(std::size_t count, const std::string& path) {
  if (count < 2)
    throw Error(path, "a route needs at least two poses, found " + std::to_string(count));
}

// The rotation closest to R (Frobenius norm): U V^T of its SVD, a reflection turned back.
// The published runs print 3 decimals, so R^T R is off by up to about 2e-3; used as it is,
// such a rotation stretches the route by as much.
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& R) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// The poses of a KITTI or Boreas benchmark file (T_world_scan), cut to max_scans, expressed
// in the first pose's frame: R_0^T R_k and R_0^T (t_k - t_0), the difference taken first so
// that UTM-sized coordinates (4e6 m) do not cost precision and the first pose is exactly at
// the origin.
MotionProfile profileFromTrajectoryFile(const std::string& path, TrajectoryFormat format,
                                        double frame_period_s, std::size_t max_scans) {
  Trajectory poses = readTrajectory(path, format);
  requireTwoPoses(poses.size(), path);
  if (max_scans > 0 && poses.size() > max_scans) poses.resize(max_scans);
  const Eigen::Matrix3d R0 = nearestRotation(poses.front().pose.topLeftCorner<3, 3>());
  const Eigen::Vector3d t0 = poses.front().pose.topRightCorner<3, 1>();
  for (auto& p : poses) {
    const Eigen::Matrix3d R = nearestRotation(p.pose.topLeftCorner<3, 3>());
    const Eigen::Vector3d t = p.pose.topRightCorner<3, 1>();
    p.pose.topLeftCorner<3, 3>() = R0.transpose() * R;
    p.pose.topRightCorner<3, 1>() = R0.transpose() * (t - t0);
  }
  return profileFromPoses(poses, frame_period_s);
}

}  // namespace

namespace {
constexpr EnumNames<RouteFileKind, 4> kRouteKindNames{
    {{RouteFileKind::kOxfordRadarOdometry, "Oxford radar_odometry.csv"},
     {RouteFileKind::kBoreasRadarPoses, "Boreas radar_poses.csv"},
     {RouteFileKind::kKittiPoses, "KITTI poses"},
     {RouteFileKind::kBoreasBenchmark, "Boreas benchmark"}}};
}  // namespace

std::string routeFileKindName(RouteFileKind kind) {
  return nameOf(kind, kRouteKindNames, "KITTI poses");
}

RouteFileKind detectRouteFile(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw Error(path, std::string("a folder, not a route file (") + kRouteKinds + ")");
  std::ifstream in = openInputFile(path, "route file");
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    // The headers the dataset readers check in full; a damaged one is reported by them.
    if (line.rfind("source_timestamp,", 0) == 0) return RouteFileKind::kOxfordRadarOdometry;
    if (line.rfind("GPSTime,", 0) == 0) return RouteFileKind::kBoreasRadarPoses;
    std::istringstream tokens(line);
    int n = 0;
    for (std::string token; tokens >> token;) ++n;
    if (n == 12) return RouteFileKind::kKittiPoses;
    if (n == 13) return RouteFileKind::kBoreasBenchmark;
    const std::string found =
        line.find(',') != std::string::npos ? "a CSV file with another header"
        : n == 8 ? "8 numbers on the first line, a TUM trajectory, which does not promise one "
                   "pose per radar frame"
                 : std::to_string(n) + " numbers on the first line";
    throw Error(path, "not a route file: " + found + " (" + kRouteKinds + ")");
  }
  throw Error(path, std::string("empty route file (") + kRouteKinds + ")");
}

MotionProfile profileFromKittiPoses(const std::string& path, double frame_period_s,
                                    std::size_t max_scans) {
  return profileFromTrajectoryFile(path, TrajectoryFormat::kKitti, frame_period_s, max_scans);
}

MotionProfile profileFromBoreasBenchmark(const std::string& path, double frame_period_s,
                                         std::size_t max_scans) {
  // readTrajectory inverts the file's T_rk_r0 to T_r0_rk, a pose like KITTI's.
  return profileFromTrajectoryFile(path, TrajectoryFormat::kBoreas, frame_period_s, max_scans);
}

MotionProfile profileFromBoreasRadarPoses(const std::string& csv_path, double frame_period_s,
                                          std::size_t max_scans) {
  const auto rows = readBoreasRadarPoses(csv_path);
  requireTwoPoses(rows.size(), csv_path);
  std::vector<std::int64_t> stamps_us;
  for (const auto& r : rows) {
    if (max_scans > 0 && stamps_us.size() == max_scans) break;
    stamps_us.push_back(r.gps_time_us);
  }
  return profileFromPoses(boreasPlanarTrajectory(rows, stamps_us, csv_path), frame_period_s);
}

MotionProfile profileFromRouteFile(const std::string& path, double frame_period_s,
                                   std::size_t max_scans) {
  switch (detectRouteFile(path)) {
    case RouteFileKind::kOxfordRadarOdometry:
      return profileFromOxfordOdometry(path, frame_period_s, max_scans);
    case RouteFileKind::kBoreasRadarPoses:
      return profileFromBoreasRadarPoses(path, frame_period_s, max_scans);
    case RouteFileKind::kKittiPoses:
      return profileFromKittiPoses(path, frame_period_s, max_scans);
    case RouteFileKind::kBoreasBenchmark:
      return profileFromBoreasBenchmark(path, frame_period_s, max_scans);
  }
  throw Error(path, "unknown route file kind");
}

}  // namespace cfear::sim
