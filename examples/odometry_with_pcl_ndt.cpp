// The odometry with PCL's NDT in place of CFEAR's registration: the same filter, motion
// compensation, guess and keyframes, only the ScanMatcher differs.
// Usage: example_odometry_with_pcl_ndt <dataset folder>   (Oxford, Boreas or MulRan)
#include <cstdio>
#include <exception>

#include "cfear/baselines/pcl_baseline_matcher.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/odometry/radar_odometry.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <dataset folder>\n", argv[0]);
    return 2;
  }
  try {
    const auto scans = cfear::openScanSequence(argv[1]);
    cfear::PclMatcherParams ndt;  // pcl::NormalDistributionsTransform, cfear_compare's best setting
    ndt.method = cfear::PclMethod::kNdt;
    ndt.input = cfear::PclInput::kFilteredPoints;
    ndt.voxel_leaf_m = 0.5;
    ndt.cell_m = 4;
    cfear::RadarOdometry odometry(cfear::presetConfig("cfear-ctf-s10", scans->kind()),
                                  cfear::makePclMatcher(ndt));
    for (std::size_t i = 0; i < scans->size(); ++i) {
      const cfear::ScanReport r = odometry.process(scans->read(i));
      std::printf("%lld %.3f %.3f %.4f%s\n", static_cast<long long>(r.timestamp_us), r.pose.x_m,
                  r.pose.y_m, r.pose.yaw_rad, r.fallback ? " (guess)" : "");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
