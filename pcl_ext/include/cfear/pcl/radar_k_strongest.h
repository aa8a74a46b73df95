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

/// CFEAR's k-strongest filter (docs/method.md, step 1) as a pcl::FilterIndices: per row of an
/// organized polar cloud (row = azimuth, column = range bin), the k points of highest
/// intensity among those with intensity >= z_min, finite x, y and intensity, and a range in
/// the x-y plane of at least the minimum distance; ties keep the nearer bin. An unorganized
/// input keeps nothing (with a PCL_ERROR). The defaults are KStrongestParams' (k = 12,
/// z_min = 60, 2.5 m); the cloud path checks no range (k <= 0 keeps nothing), filterScan()
/// throws cfear::Error outside validateKStrongestParams' ranges.
/// \tparam PointT a point type with x, y and intensity; the library is compiled for
/// PointRadar and pcl::PointXYZI, other types need PCL_NO_PRECOMPILE (or the impl header)
template <typename PointT>
class RadarKStrongestFilter : public pcl::FilterIndices<PointT> {
 public:
  using PointCloud = pcl::PointCloud<PointT>;  ///< the input and filterScan()'s output
  using Ptr = std::shared_ptr<RadarKStrongestFilter<PointT>>;  ///< shared pointer to a filter
  /// Shared pointer to a const filter.
  using ConstPtr = std::shared_ptr<const RadarKStrongestFilter<PointT>>;

  /// As every pcl::FilterIndices: with extract_removed_indices, getRemovedIndices() returns
  /// the indices the filter removed.
  explicit RadarKStrongestFilter(bool extract_removed_indices = false)
      : pcl::FilterIndices<PointT>(extract_removed_indices) {
    this->filter_name_ = "RadarKStrongestFilter";
  }

  /// Points kept per azimuth, k (KStrongestParams::k, default 12).
  void setK(int k) { params_.k = k; }
  /// Points kept per azimuth, k.
  int getK() const { return params_.k; }
  /// Minimum intensity z_min (raw sensor units, 0..255; default 60).
  void setMinIntensity(double z_min) { params_.z_min = z_min; }
  /// Minimum intensity z_min, raw sensor units.
  double getMinIntensity() const { return params_.z_min; }
  /// Points nearer the sensor than this, in metres in the x-y plane, are ignored (default
  /// 2.5: the transmitter leaks into the first bins).
  void setMinDistance(double metres) { params_.min_distance_m = metres; }
  /// The minimum distance, metres.
  double getMinDistance() const { return params_.min_distance_m; }
  /// All three settings at once (the odometry's OdometryConfig::filter).
  void setParams(const KStrongestParams& params) { params_ = params; }
  /// All three settings.
  const KStrongestParams& getParams() const { return params_; }

  /// Direct path: the kept bins of `scan` as points (x, y, z = 0, intensity, time offset of
  /// the azimuth where PointT has that field), azimuth by azimuth, nearest bin first; the
  /// output's header stamp is the scan's timestamp in microseconds. Throws cfear::Error (as
  /// kStrongestPoints) for a scan validatePolarScan refuses or settings out of range.
  void filterScan(const PolarScan& scan, PointCloud& output) const;

 protected:
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::removed_indices_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;

  /// The kept indices (or, with setNegative(true), the others), in input order.
  void applyFilter(pcl::Indices& indices) override;

 private:
  KStrongestParams params_;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/radar_k_strongest.hpp"
#endif
