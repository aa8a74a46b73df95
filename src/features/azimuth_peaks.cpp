#include "cfear/features/azimuth_peaks.h"

#include <cmath>

#include "cfear/error.h"

namespace cfear {

void validateAzimuthPeakParams(const AzimuthPeakParams& params) {
  if (!(params.peaks_per_azimuth >= 1 && params.peaks_per_azimuth <= 4096))
    throw Error("", "peaks per azimuth must be within [1, 4096]");
  if (!(params.z_min >= 0 && params.z_min <= 255))
    throw Error("", "peak z_min must be within [0, 255]");
  if (!(params.min_separation_m >= 0 && params.min_separation_m <= 100))
    throw Error("", "peak separation must be within [0, 100] m");
  if (!(params.min_distance_m >= 0 && params.min_distance_m <= 1e4))
    throw Error("", "peak minimum distance must be within [0, 1e4] m");
}

namespace {

// Marks the candidates (bins in range order, values row[bin]) that are peaks: stronger than
// every candidate up to `gap` bins before, at least as strong as every one up to `gap` after.
// Each direction is one pass with a queue of candidates of decreasing value, so a saturated
// row costs the same per bin as a sparse one.
void markPeaks(const std::uint8_t* row, const std::vector<int>& c, int gap, std::vector<int>& queue,
               std::vector<char>& peak) {
  const std::size_t n = c.size();
  peak.assign(n, 1);
  // Forward: the strongest earlier candidate within gap must be weaker.
  queue.clear();
  std::size_t head = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (head < queue.size() && c[queue[head]] < c[i] - gap) ++head;
    if (head < queue.size() && row[c[queue[head]]] >= row[c[i]]) peak[i] = 0;
    while (queue.size() > head && row[c[queue.back()]] <= row[c[i]]) queue.pop_back();
    queue.push_back(static_cast<int>(i));
  }
  // Backward: the strongest later candidate within gap must not be stronger.
  queue.clear();
  head = 0;
  for (std::size_t j = n; j-- > 0;) {
    while (head < queue.size() && c[queue[head]] > c[j] + gap) ++head;
    if (head < queue.size() && row[c[queue[head]]] > row[c[j]]) peak[j] = 0;
    while (queue.size() > head && row[c[queue.back()]] <= row[c[j]]) queue.pop_back();
    queue.push_back(static_cast<int>(j));
  }
}

}  // namespace

void azimuthPeaks(const PolarScan& scan, const AzimuthPeakParams& params, RadarPoints& points,
                  AzimuthPeakScratch& scratch) {
  points.clear();
  const int begin = scan.firstBinAtRange(params.min_distance_m);
  const int z_min = static_cast<int>(std::ceil(params.z_min));
  const int gap = static_cast<int>(std::ceil(params.min_separation_m / scan.range_resolution_m));
  TopKBins<std::uint8_t>& top = scratch.top;
  top.reset(params.peaks_per_azimuth);
  for (int a = 0; a < scan.num_azimuths; ++a) {
    const std::uint8_t* row = scan.row(a);
    scratch.candidates.clear();
    for (int b = begin; b < scan.num_bins; ++b)
      if (row[b] >= z_min) scratch.candidates.push_back(b);
    if (scratch.candidates.empty()) continue;
    markPeaks(row, scratch.candidates, gap, scratch.window, scratch.peak);
    top.clear();
    for (std::size_t i = 0; i < scratch.candidates.size(); ++i)
      if (scratch.peak[i]) top.offer(row[scratch.candidates[i]], scratch.candidates[i]);
    top.binsAscending(scratch.bins);
    const float c = static_cast<float>(std::cos(scan.azimuth_rad[a]));
    const float s = static_cast<float>(std::sin(scan.azimuth_rad[a]));
    const float dt = static_cast<float>(scan.azimuthTimeOffset_s(a));
    for (const int bin : scratch.bins) {
      const float range = static_cast<float>(scan.binRange_m(bin));
      points.push_back({range * c, range * s, static_cast<float>(row[bin]), dt});
    }
  }
}

}  // namespace cfear
