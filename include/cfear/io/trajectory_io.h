#pragma once
// Trajectory files. In memory a pose is always T_world_scan (the scan's pose in the world,
// the first scan usually at identity). Formats:
//   KITTI  : 12 numbers per line, the top 3x4 of T_world_scan, row-major; no timestamps.
//   TUM    : "t x y z qx qy qz qw", t in seconds (read by evo and most tools).
//   Boreas : "<us> r11 r12 r13 t1 r21 r22 r23 t2 r31 r32 r33 t3", the Boreas odometry
//            benchmark layout. pyboreas stores T_rk_r0 (world -> scan), the inverse of our
//            pose, so the writer inverts and the reader inverts back.
// Writers are atomic (temporary file + rename) and print enough digits that reading a file
// back gives the printed values exactly (17 significant digits for the matrix entries).
#include <string>

#include "cfear/pose.h"

namespace cfear {

enum class TrajectoryFormat { kKitti, kTum, kBoreas };

// "kitti", "tum", "boreas"; throws cfear::Error for anything else.
TrajectoryFormat trajectoryFormatFromName(const std::string& name);
std::string trajectoryFormatName(TrajectoryFormat format);
// File extension convention used by the tools: KITTI and Boreas ".txt", TUM ".tum".
std::string trajectoryFileSuffix(TrajectoryFormat format);

void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format);

// The format of a trajectory file, from the count of numbers on its first line that is not
// empty or a comment: 12 KITTI, 13 Boreas, 8 TUM. Throws cfear::Error naming the file for an
// empty file or another count.
TrajectoryFormat detectTrajectoryFormat(const std::string& path);

// Throws cfear::Error naming `where` unless the pose's rotation block is orthonormal (to 1e-2,
// files printed with 3 decimals pass) with determinant +1 and its bottom row 0 0 0 1: an
// all-zero, scaled or sheared matrix is not a pose.
void requireRigid(const Eigen::Matrix4d& pose, const std::string& where);

// Throws cfear::Error naming the file and line on a malformed line, non-finite value,
// or (TUM, Boreas) timestamps that do not increase. KITTI poses get timestamp 0.
// At most kMaxTrajectoryPoses poses (a larger file is refused, not read into memory), each
// within kMaxPoseTranslation_m of the origin. writeTrajectory writes only what this reads
// back: at least one pose, rigid poses within those limits, and for TUM and Boreas increasing
// stamps.
constexpr std::size_t kMaxTrajectoryPoses = 2000000;
constexpr double kMaxPoseTranslation_m = 1e8;
Trajectory readTrajectory(const std::string& path, TrajectoryFormat format);

}  // namespace cfear
