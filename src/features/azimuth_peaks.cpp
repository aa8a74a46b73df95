#include "cfear/features/azimuth_peaks.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cfear/error.h"
#include "features/param_bounds.h"

namespace cfear {

void validateAzimuthPeakParams(const AzimuthPeakParams& params) {
  if (!(params.peaks_per_azimuth >= 1 && params.peaks_per_azimuth <= 4096))
    throw Error("", "peaks per azimuth must be within [1, 4096]");
  if (!(params.z_min >= 0 && params.z_min <= 255))
    throw Error("", "peak z_min must be within [0, 255]");
  bounds::requireWithin(params.min_separation_m, bounds::kPeakSeparation, "peak separation");
  if (!(params.min_distance_m >= 0 && params.min_distance_m <= 1e4))
    throw Error("", "peak minimum distance must be within [0, 1e4] m");
}

namespace {

// Calls on_bin(bin) for each bin of [begin, end) whose intensity is at least z_min, in range
// order. Most of a radar row is noise below z_min: whole blocks of 64 bins are skipped with one
// compare.
template <typename OnBin>
void forBinsAtLeast(const std::uint8_t* row, int begin, int end, int z_min, OnBin on_bin) {
  if (z_min > 255) return;
  const auto need = static_cast<std::uint8_t>(std::max(z_min, 0));
  int b = begin;
#if defined(__SSE2__)
  const __m128i thr = _mm_set1_epi8(static_cast<char>(need));
  // v >= need  <=>  max(v, need) == v (unsigned bytes); mask bit i set for such bytes.
  const auto atLeast = [&](__m128i v) {
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, thr), v)));
  };
  for (; b + 64 <= end; b += 64) {
    const auto* p = reinterpret_cast<const __m128i*>(row + b);
    const __m128i v[4] = {_mm_loadu_si128(p), _mm_loadu_si128(p + 1), _mm_loadu_si128(p + 2),
                          _mm_loadu_si128(p + 3)};
    if (atLeast(_mm_max_epu8(_mm_max_epu8(v[0], v[1]), _mm_max_epu8(v[2], v[3]))) == 0) continue;
    for (int q = 0; q < 4; ++q)
      for (unsigned mask = atLeast(v[q]); mask; mask &= mask - 1)
        on_bin(b + 16 * q + __builtin_ctz(mask));
  }
#endif
  for (; b < end; ++b)
    if (row[b] >= need) on_bin(b);
}

}  // namespace

void azimuthPeaks(const PolarScan& scan, const AzimuthPeakParams& params, RadarPoints& points,
                  AzimuthPeakScratch& scratch) {
  points.clear();
  validateAzimuthPeakParams(params);
  validatePolarScan(scan, scan.name);  // a reference: no allocation per scan
  const int begin = scan.firstBinAtRange(params.min_distance_m);
  const int z_min = static_cast<int>(std::ceil(params.z_min));
  const int gap = static_cast<int>(std::ceil(params.min_separation_m / scan.range_resolution_m));
  TopKBins<std::uint8_t>& top = scratch.top;
  top.reset(params.peaks_per_azimuth);
  for (int a = 0; a < scan.num_azimuths; ++a) {
    const std::uint8_t* row = scan.row(a);
    // Echoes: runs of bins at least z_min whose gaps are at most `gap` bins; each offers its
    // strongest bin (the nearest of equal ones) when it ends.
    top.clear();
    int echo_bin = -1, last_bin = -1;
    const auto endEcho = [&] {
      if (echo_bin >= 0) top.offer(row[echo_bin], echo_bin);
    };
    forBinsAtLeast(row, begin, scan.num_bins, z_min, [&](int bin) {
      if (echo_bin < 0 || bin - last_bin > gap) {
        endEcho();
        echo_bin = bin;
      } else if (row[bin] > row[echo_bin]) {
        echo_bin = bin;
      }
      last_bin = bin;
    });
    endEcho();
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
