#pragma once
// The 11 real Oxford scans as filtered clouds and surface features, for registration tests.
#include <memory>
#include <vector>

#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/motion_compensation.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/scan_sequence.h"
#include "test_data.h"

namespace cfear::test {

struct OxfordScans {
  std::unique_ptr<ScanSequence> sequence;
  std::vector<PolarScan> scans;

  OxfordScans() : sequence(openScanSequence(dataPath("oxford_tiny"))) {
    for (std::size_t i = 0; i < sequence->size(); ++i) scans.push_back(sequence->read(i));
  }
  // k = 12, z_min = 60 points, motion-compensated with `motion` over one sweep if given.
  pcl::PointCloud<PointRadar>::Ptr points(std::size_t i, const Planar* motion = nullptr) const {
    pcl::PointCloud<PointRadar>::Ptr cloud(new pcl::PointCloud<PointRadar>);
    RadarKStrongestFilter<PointRadar> filter;
    filter.filterScan(scans[i], *cloud);
    if (motion) compensateMotion(*cloud, *motion, scans[i].sweepDuration_s());
    return cloud;
  }
  pcl::PointCloud<PointSurface>::Ptr features(std::size_t i, const Planar* motion = nullptr) const {
    GridNormalEstimation<PointRadar> estimator;
    estimator.setInputCloud(points(i, motion));
    pcl::PointCloud<PointSurface>::Ptr out(new pcl::PointCloud<PointSurface>);
    estimator.compute(*out);
    return out;
  }
  // Ground-truth motion from scan i-1 to scan i, T_{i-1}^-1 T_i.
  Planar groundTruthMotion(std::size_t i) const {
    const auto& gt = *sequence->groundTruth();
    return toPlanar(rigidInverse(gt[i - 1].pose) * gt[i].pose);
  }
};

}  // namespace cfear::test
