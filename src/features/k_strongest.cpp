#include "cfear/features/k_strongest.h"

#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cfear/error.h"
#include "features/param_bounds.h"

namespace cfear {

void validateKStrongestParams(const KStrongestParams& params) {
  bounds::requireWithin(params.k, bounds::kK, "k");
  bounds::requireWithin(params.z_min, bounds::kZmin, "z_min");
  bounds::requireWithin(params.min_distance_m, bounds::kMinDistance, "min_distance_m");
}

namespace {

void validateInput(const PolarScan& scan, const KStrongestParams& params) {
  validateKStrongestParams(params);
  validatePolarScan(scan, scan.name);  // a reference: no allocation per scan
}

}  // namespace

void kStrongestInRowU8(const std::uint8_t* row, int begin, int end, int z_min,
                       TopKBins<std::uint8_t>& top) {
  top.clear();
  if (z_min > 255) return;
  // A bin can only matter if it reaches `need`: z_min until the set is full, then one more
  // than the weakest kept value. Most of a radar row is noise below z_min, so whole blocks
  // are skipped with one compare.
  int need = z_min < 0 ? 0 : z_min;
  int b = begin;
#if defined(__SSE2__)
  // v >= need  <=>  max(v, need) == v (unsigned bytes); mask bit i set for such bytes.
  auto atLeast = [](__m128i v, __m128i thr) {
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, thr), v)));
  };
  while (b + 64 <= end) {
    // The scan streams from memory once (1.5 MB for Oxford): asking for the line 1 KB ahead
    // keeps the loads from waiting on it.
    __builtin_prefetch(row + b + 1024);
    const auto* p = reinterpret_cast<const __m128i*>(row + b);
    const __m128i v0 = _mm_loadu_si128(p), v1 = _mm_loadu_si128(p + 1);
    const __m128i v2 = _mm_loadu_si128(p + 2), v3 = _mm_loadu_si128(p + 3);
    const __m128i thr = _mm_set1_epi8(static_cast<char>(need));
    // One test for 64 bins: the common case is a block of pure noise floor.
    if (atLeast(_mm_max_epu8(_mm_max_epu8(v0, v1), _mm_max_epu8(v2, v3)), thr) == 0) {
      b += 64;
      continue;
    }
    const __m128i vs[4] = {v0, v1, v2, v3};
    for (int q = 0; q < 4; ++q) {
      unsigned mask = atLeast(vs[q], _mm_set1_epi8(static_cast<char>(need)));
      while (mask) {
        const int bin = b + 16 * q + __builtin_ctz(mask);
        mask &= mask - 1;
        if (row[bin] < need) continue;  // `need` may have risen within this block
        top.offer(row[bin], bin);
        if (top.full()) {
          need = top.weakest() + 1;
          if (need > 255) return;
        }
      }
    }
    b += 64;
  }
#endif
  for (; b < end; ++b) {
    if (row[b] < need) continue;
    top.offer(row[b], b);
    if (top.full()) {
      need = top.weakest() + 1;
      if (need > 255) return;
    }
  }
}

std::vector<PolarBin> kStrongestBins(const PolarScan& scan, const KStrongestParams& params) {
  validateInput(scan, params);
  std::vector<PolarBin> kept;
  kept.reserve(static_cast<std::size_t>(scan.num_azimuths) * params.k);
  const int begin = scan.firstBinAtRange(params.min_distance_m);
  const int z_min = static_cast<int>(std::ceil(params.z_min));  // integer intensities
  TopKBins<std::uint8_t> top(params.k);
  std::vector<int> bins;
  for (int a = 0; a < scan.num_azimuths; ++a) {
    kStrongestInRowU8(scan.row(a), begin, scan.num_bins, z_min, top);
    top.binsAscending(bins);
    for (int bin : bins) kept.push_back({a, bin});
  }
  return kept;
}

void kStrongestPoints(const PolarScan& scan, const KStrongestParams& params, RadarPoints& points) {
  KStrongestScratch scratch;
  kStrongestPoints(scan, params, points, scratch);
}

void kStrongestPoints(const PolarScan& scan, const KStrongestParams& params, RadarPoints& points,
                      KStrongestScratch& scratch) {
  points.clear();
  validateInput(scan, params);
  const int begin = scan.firstBinAtRange(params.min_distance_m);
  const int z_min = static_cast<int>(std::ceil(params.z_min));
  TopKBins<std::uint8_t>& top = scratch.top;
  top.reset(params.k);
  std::vector<int>& bins = scratch.bins;
  bins.reserve(params.k);
  for (int a = 0; a < scan.num_azimuths; ++a) {
    kStrongestInRowU8(scan.row(a), begin, scan.num_bins, z_min, top);
    top.binsAscending(bins);
    if (bins.empty()) continue;
    // One sin/cos per azimuth, not per point.
    const float c = static_cast<float>(std::cos(scan.azimuth_rad[a]));
    const float s = static_cast<float>(std::sin(scan.azimuth_rad[a]));
    const float dt = static_cast<float>(scan.azimuthTimeOffset_s(a));
    for (const int bin : bins) {
      const float range = static_cast<float>(scan.binRange_m(bin));
      points.push_back({range * c, range * s, static_cast<float>(scan.row(a)[bin]), dt});
    }
  }
}

}  // namespace cfear
