#pragma once
// RadarKStrongestFilter: CFEAR's k-strongest filter as a pcl::FilterIndices.
//
// PCL users give it an organized polar cloud (height = azimuths, width = range bins, e.g.
// from cfear::polarScanToCloud) and use it like any PCL filter (filter(indices) or
// filter(cloud), setNegative, setKeepOrganized, removed indices). The odometry calls
// filterScan(), which reads the PolarScan's 8-bit rows directly; both run the kernel in
// cfear/features/k_strongest.h, so they keep identical bins.
#include <pcl/filters/filter_indices.h>

#include "cfear/features/k_strongest.h"
#include "cfear/polar_scan.h"

namespace cfear {

template <typename PointT>
class RadarKStrongestFilter : public pcl::FilterIndices<PointT> {
 public:
  using PointCloud = pcl::PointCloud<PointT>;
  using Ptr = std::shared_ptr<RadarKStrongestFilter<PointT>>;
  using ConstPtr = std::shared_ptr<const RadarKStrongestFilter<PointT>>;

  explicit RadarKStrongestFilter(bool extract_removed_indices = false)
      : pcl::FilterIndices<PointT>(extract_removed_indices) {
    this->filter_name_ = "RadarKStrongestFilter";
  }

  void setK(int k) { params_.k = k; }
  int getK() const { return params_.k; }
  // Minimum intensity z_min (raw sensor units, 0..255).
  void setMinIntensity(double z_min) { params_.z_min = z_min; }
  double getMinIntensity() const { return params_.z_min; }
  void setMinDistance(double metres) { params_.min_distance_m = metres; }
  double getMinDistance() const { return params_.min_distance_m; }
  void setParams(const KStrongestParams& params) { params_ = params; }
  const KStrongestParams& getParams() const { return params_; }

  // Direct path: the kept bins of `scan` as points (x, y, z = 0, intensity, time offset of
  // the azimuth where PointT has that field), azimuth by azimuth, nearest bin first.
  void filterScan(const PolarScan& scan, PointCloud& output) const;

 protected:
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::removed_indices_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;

  void applyFilter(pcl::Indices& indices) override;

 private:
  KStrongestParams params_;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/radar_k_strongest.hpp"
#endif
