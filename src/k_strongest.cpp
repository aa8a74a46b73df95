#include "cfear/k_strongest.h"

#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace cfear {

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
  while (b + 32 <= end) {
    const __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + b));
    const __m128i hi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + b + 16));
    const __m128i thr = _mm_set1_epi8(static_cast<char>(need));
    // v >= need  <=>  max(v, need) == v (unsigned)
    const unsigned mask_lo = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(lo, thr), lo)));
    const unsigned mask_hi = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(hi, thr), hi)));
    unsigned mask = mask_lo | (mask_hi << 16);
    while (mask) {
      const int bin = b + __builtin_ctz(mask);
      mask &= mask - 1;
      if (row[bin] >= need) {
        top.offer(row[bin], bin);
        if (top.full()) {
          need = top.weakest() + 1;
          if (need > 255) return;
        }
      }
    }
    b += 32;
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
  std::vector<PolarBin> kept;
  if (params.k <= 0 || scan.num_azimuths <= 0) return kept;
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

}  // namespace cfear
