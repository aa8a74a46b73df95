#pragma once
// The registrations a PCL user would reach for instead of CFEAR, as ScanMatchers for the
// same odometry pipeline (cfear_compare): pcl::IterativeClosestPoint (with PCL's 2-D
// transformation estimation, since the radar moves in the plane),
// pcl::GeneralizedIterativeClosestPoint, pcl::NormalDistributionsTransform (3-D, on z = 0
// clouds) and pcl::NormalDistributionsTransform2D (its grid set to cover the scan).
//
// Each registers the scan, as pcl::PointXYZ, to the union of its keyframes expressed in the
// newest keyframe's frame (float stays precise far from the start, and NDT-2D's grid is
// centred there). The target is rebuilt only when the keyframes change, so ICP's k-d tree,
// GICP's target covariances and NDT's voxel grid are reused between scans. The inputs are
// CFEAR's surface points (their means) or the filtered points, optionally through a
// pcl::VoxelGrid.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfear/odometry/scan_matcher.h"

namespace cfear {

enum class PclMethod { kIcp, kGicp, kNdt, kNdt2d };
enum class PclInput { kSurfacePoints, kFilteredPoints };

struct PclMatcherParams {
  PclMethod method = PclMethod::kIcp;
  PclInput input = PclInput::kSurfacePoints;
  double voxel_leaf_m = 0;          // filtered points only; 0 keeps every point
  double max_correspondence_m = 2;  // ICP, GICP
  double cell_m = 2;                // NDT voxel resolution, NDT-2D grid step
  double grid_half_extent_m = 200;  // NDT-2D: half width of the grid (covers range + keyframes)
  double ndt2d_step_size = 1;       // NDT-2D: factor on each Newton step (PCL's default 1)
  int max_iterations = 50;          // PCL's default for NDT is 35, ICP's 10: too few from a guess
  double transformation_epsilon = 1e-6;  // squared translation change (m^2) that ends the loop
};

std::string pclMethodName(PclMethod method);  // "pcl-icp", "pcl-gicp", "pcl-ndt", "pcl-ndt2d"
std::optional<PclMethod> pclMethodFromName(const std::string& name);  // empty if unknown
// One setting as the sweep builds it: `value` is d_max for ICP and GICP, the cell size for
// NDT and NDT-2D; filtered points go through a 0.5 m voxel grid.
PclMatcherParams pclSetting(PclMethod method, PclInput input, double value,
                            double ndt2d_step_size = 1);
// The swept settings in a few words, e.g. "surface points, d_max 2 m".
std::string pclSettingText(const PclMatcherParams& params);
std::unique_ptr<ScanMatcher> makePclMatcher(const PclMatcherParams& params);

// The small sweep cfear_compare gives each method (docs/performance.md, "Side by side with
// PCL's registrations"):
//   ICP, GICP: surface points or filtered points (0.5 m voxels) x d_max 1, 2, 4 m;
//   NDT:       filtered points (0.5 m voxels) x cell 2, 4, 8 m (surface points are too sparse
//              for the 6 points per voxel PCL's NDT needs);
//   NDT-2D:    filtered points (0.5 m voxels) x cell 2, 4, 8 m x Newton step 1, 0.1, 0.03.
std::vector<PclMatcherParams> pclSweep(PclMethod method);

}  // namespace cfear
