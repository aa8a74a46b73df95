#pragma once
// Real routes for the simulator to drive along, read from the trajectory files of the three
// datasets and of the seed paper's published runs:
//   Oxford   gt/radar_odometry.csv: relative motion between consecutive radar scans, chained
//   Boreas   applanix/radar_poses.csv: the radar's pose at every scan (GPSTime = scan name)
//   KITTI    12 numbers a line, one 3x4 pose per radar frame (the published runs' gt/01.txt);
//            no timestamps
//   Boreas benchmark  "<us> <12 numbers of T_rk_r0>" (the runs' gt/boreas/<sequence>01.txt)
// Every route becomes planar poses relative to its first pose (the first is the origin;
// z, roll and pitch are dropped after expressing the route in the first pose's frame), one
// per real radar frame, pose k placed at t = k * frame_period_s. SimulatedSequence passes its
// sweep period, so simulated scan k is taken at real pose k exactly: the real frame rate is
// replayed at the simulator's sweep rate (a 4 Hz recording simulated at 4 Hz keeps its real
// speeds; a file recorded at another rate would be driven faster or slower). The files'
// timestamps only order the poses. `max_scans` > 0 keeps the first max_scans poses.
//
// The files describe the same drive differently: for boreas-2021-09-02-11-42, pyboreas'
// radar_poses.csv moves the radar along its x axis (0.1 degrees off on average), while the
// seed paper's ground truth (job_22/gt, KITTI and benchmark alike) moves it 1.2 degrees to
// the side of its x axis and is turned by 1.3 degrees about the start; lengths and heading
// changes agree (tests/core/test_route_profile.cpp). The simulator drives what the file says.
#include <cstddef>
#include <string>

#include "cfear/sim/motion_profile.h"

namespace cfear::sim {

enum class RouteFileKind { kOxfordRadarOdometry, kBoreasRadarPoses, kKittiPoses, kBoreasBenchmark };

// "Oxford radar_odometry.csv", "Boreas radar_poses.csv", "KITTI poses", "Boreas benchmark".
std::string routeFileKindName(RouteFileKind kind);

// The kind of a route file from its first line that is not empty: the header of Oxford's or
// Boreas' CSV, else the count of numbers (12 KITTI, 13 Boreas benchmark). Throws
// cfear::Error naming the file for a missing or empty file and anything else (another CSV,
// a TUM file, another count of numbers).
RouteFileKind detectRouteFile(const std::string& path);

// The file's first pose must be a rotation to within the print precision of the published
// runs (3 decimals); it is made exactly orthonormal before the route is expressed in its
// frame, so the route's planar lengths are the file's, not stretched by the rounding.
// frame_period_s: the file has no timestamps, so the caller states the frame rate (0.25 s,
// the 4 Hz of the radars these files come from).
MotionProfile profileFromKittiPoses(const std::string& path, double frame_period_s = 0.25,
                                    std::size_t max_scans = 0);
// T_first_scan as the Boreas sequence reader builds its ground truth (boreasPlanarTrajectory).
MotionProfile profileFromBoreasRadarPoses(const std::string& csv_path, double frame_period_s = 0.25,
                                          std::size_t max_scans = 0);
MotionProfile profileFromBoreasBenchmark(const std::string& path, double frame_period_s = 0.25,
                                         std::size_t max_scans = 0);

// The one entry point: detects the kind (detectRouteFile) and reads the route with the
// matching function above (Oxford: profileFromOxfordOdometry).
MotionProfile profileFromRouteFile(const std::string& path, double frame_period_s = 0.25,
                                   std::size_t max_scans = 0);

}  // namespace cfear::sim
