#pragma once
// The 11 real Oxford scans as filtered points and surface points, for registration tests
// (tests/pcl/oxford_clouds.h gives the same as PCL clouds).
#include <memory>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/features/motion_compensation.h"
#include "cfear/odometry/scan_matcher.h"
#include "test_data.h"

namespace cfear::test {

// One scan's k-strongest points and surface points, as a matcher is handed them, and its
// azimuth peaks when a test gives them (the odometry does for CfearMatcher's slide).
struct ScanData {
  RadarPoints points;
  std::vector<SurfaceFeature> features;
  std::int64_t timestamp_us = 0;
  RadarPoints peaks;
  MatcherScan view() const {
    MatcherScan scan{points, features, timestamp_us, {}};
    if (!peaks.empty()) scan.peaks = [this]() -> const RadarPoints& { return peaks; };
    return scan;
  }
};

struct OxfordScans {
  std::unique_ptr<ScanSequence> sequence;
  std::vector<PolarScan> scans;

  OxfordScans() : sequence(openScanSequence(dataPath("oxford_tiny"))) {
    for (std::size_t i = 0; i < sequence->size(); ++i) scans.push_back(sequence->read(i));
  }
  // k = 12, z_min = 60 points and their surface points (r = 3), motion-compensated with
  // `motion` over one sweep if given.
  ScanData data(std::size_t i, const Se2* motion = nullptr) const {
    ScanData d;
    kStrongestPoints(scans[i], {}, d.points);
    if (motion) compensateMotion(d.points, *motion, scans[i].sweepDuration_s());
    d.features = gridSurfaceFeatures(d.points, {});
    d.timestamp_us = scans[i].timestamp_us;
    return d;
  }
  // Ground-truth motion from scan i-1 to scan i, T_{i-1}^-1 T_i.
  Se2 groundTruthMotion(std::size_t i) const {
    const auto& gt = *sequence->groundTruth();
    return Se2::fromMatrix(rigidInverse(gt[i - 1].pose) * gt[i].pose);
  }
};

}  // namespace cfear::test
