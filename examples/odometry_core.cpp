// CFEAR radar odometry through cfear::core alone, no PCL: a dataset folder (Oxford, Boreas or
// MulRan, detected from the layout) in, one pose per scan out, and the drift when the folder
// has ground truth.
// Usage: example_odometry_core <dataset folder>
#include <cstdio>
#include <exception>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/eval/drift_metric.h"
#include "cfear/odometry/radar_odometry.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <dataset folder>\n", argv[0]);
    return 2;
  }
  try {
    const auto scans = cfear::openScanSequence(argv[1]);
    cfear::RadarOdometry odometry(cfear::presetConfig("cfear-ctf-s10", scans->kind()));
    for (std::size_t i = 0; i < scans->size(); ++i) {
      const cfear::ScanReport r = odometry.process(scans->read(i));
      std::printf("%lld %.3f %.3f %.4f\n", static_cast<long long>(r.timestamp_us), r.pose.x_m,
                  r.pose.y_m, r.pose.yaw_rad);
    }
    if (scans->groundTruth()) {
      const auto drift = cfear::kittiDrift(*scans->groundTruth(), odometry.trajectory());
      if (!drift.segments.empty())
        std::printf("drift %.2f %% / %.2f deg/100m\n", drift.translation_percent,
                    drift.rotation_deg_per_100m);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_odometry_core: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
