#pragma once
// Beyond CFEAR, for the weak direction of a degenerate scene (slide_along.h): the strongest
// returns of each azimuth that stand out of their neighbourhood, one point per echo.
//
// The k-strongest filter keeps the k highest *bins*. A radar spreads one echo over a dozen
// bins or more (the range response, and at grazing incidence the beam's footprint along a
// wall), so on a road between barriers the 12 kept bins of almost every azimuth are one piece
// of barrier: the trees, fences, bridge ends and posts beyond it, which are what fixes the
// motion along the road, are never kept (measured on the simulated motorway: with the true
// poses, the k-strongest points find the along-track shift between consecutive scans in 85 %
// of the scans, one point per echo in 96-98 %; docs/motorway.md, "What keeps it now").
//
// An echo is a run of bins of intensity at least z_min whose gaps are at most
// min_separation_m; its point is its strongest bin (the nearest of equal ones). The
// peaks_per_azimuth strongest echoes of each azimuth are kept, ties to the nearer. With no
// separation every bin is an echo of its own: the k-strongest bins.
#include "cfear/features/k_strongest.h"
#include "cfear/features/radar_point.h"
#include "cfear/polar_scan.h"

namespace cfear {

/// What counts as an echo and how many of each azimuth are kept (docs/method.md, M16).
struct AzimuthPeakParams {
  /// The strongest echoes kept per azimuth; [1, 4096] (OdometryConfig::slide_points also
  /// takes 0: the k-strongest points instead).
  int peaks_per_azimuth = 6;
  double z_min = 60.0;            ///< raw 0..255 units, as the k-strongest filter's; [0, 255]
  double min_separation_m = 1.0;  ///< gaps up to this join bins into one echo, m; [0, 100]
  /// Bins closer than this are ignored (transmitter leakage), m; [0, 1e4].
  double min_distance_m = 2.5;
};

/// Throws cfear::Error (naming the parameter) for values outside their range.
void validateAzimuthPeakParams(const AzimuthPeakParams& params);

/// The buffers of the extraction, kept by a caller that extracts scan after scan.
struct AzimuthPeakScratch {
  std::vector<int> bins;          ///< one azimuth's kept bins
  TopKBins<std::uint8_t> top{0};  ///< one azimuth's strongest echoes so far
};

/// The peaks as points (x = r cos(theta), y = r sin(theta) at the bin centre's range, the raw
/// intensity and the azimuth's time offset), azimuth by azimuth, nearest first; `points` is
/// overwritten, its capacity reused. Throws cfear::Error (naming the scan) for a scan
/// validatePolarScan refuses or parameters validateAzimuthPeakParams refuses.
void azimuthPeaks(const PolarScan& scan, const AzimuthPeakParams& params, RadarPoints& points,
                  AzimuthPeakScratch& scratch);

}  // namespace cfear
