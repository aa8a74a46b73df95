#pragma once
// The k-strongest filter of CFEAR (docs/method.md, step 1): per azimuth, keep the k bins of
// highest intensity among the bins with intensity >= z_min whose range is at least
// min_distance. Ties keep the nearer bin, so the kept set equals a stable sort by intensity
// (descending) then bin (ascending), cut at k.
//
// One kernel serves both entry points: the uint8 polar-scan path (with a SIMD pre-scan that
// skips runs of bins that cannot enter the top k) and the PCL FilterIndices path over an
// organized cloud (any intensity type, through an accessor).
#include <cstdint>
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/polar_scan.h"

namespace cfear {

/// The k-strongest filter's settings (docs/method.md, step 1); validateKStrongestParams
/// gives their ranges.
struct KStrongestParams {
  int k = 12;           ///< bins kept per azimuth; [1, 4096]
  double z_min = 60.0;  ///< minimum intensity (raw 0..255 units); [0, 255]
  /// Bins closer than this are ignored (near-range artefacts), m; [0, 1000].
  double min_distance_m = 2.5;
};

/// Running top-k of (intensity, bin). Bins are offered in increasing order, so the kept
/// entries are stored in bin order (a new one is appended) and the answer needs no sort; the
/// weakest entry, the one a stronger bin evicts, is found again only when the set changes
/// while full.
/// \tparam Intensity the bins' intensity type (std::uint8_t for scans, float for PCL clouds)
template <typename Intensity>
class TopKBins {
 public:
  /// Keeps the k strongest bins offered (k <= 0: none).
  explicit TopKBins(int k) { reset(k); }
  /// Keeps k bins from now on (emptied; the capacity of earlier ones is reused).
  void reset(int k) {
    k_ = k;
    entries_.clear();
    entries_.reserve(k > 0 ? k : 0);
  }
  /// Empties the set for the next azimuth; k stays.
  void clear() { entries_.clear(); }
  /// Whether k bins are kept, so that a new bin must beat weakest() to enter.
  bool full() const { return static_cast<int>(entries_.size()) >= k_; }
  /// Smallest intensity currently kept (valid when full()).
  Intensity weakest() const { return entries_[weakest_].value; }
  /// A candidate equal to the weakest kept value loses the tie (it is farther): it must be
  /// strictly stronger to enter a full set, and of equal weakest values the farthest leaves.
  void offer(Intensity value, int bin) {
    if (k_ <= 0) return;
    if (full()) {
      if (!(value > entries_[weakest_].value)) return;
      entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(weakest_));
    }
    entries_.push_back({value, bin});
    if (full()) findWeakest();
  }
  /// The kept bins in increasing bin order.
  void binsAscending(std::vector<int>& bins) const {
    bins.clear();
    for (const auto& e : entries_) bins.push_back(e.bin);
  }

 private:
  struct Entry {
    Intensity value;
    int bin;
  };
  // The smallest value; of equal ones the last (farthest) entry.
  void findWeakest() {
    std::size_t w = 0;
    for (std::size_t i = 1; i < entries_.size(); ++i)
      if (!(entries_[w].value < entries_[i].value)) w = i;
    weakest_ = w;
  }
  int k_;
  std::vector<Entry> entries_;  // in increasing bin order
  std::size_t weakest_ = 0;     // index of the weakest entry when full
};

/// Generic kernel: offers every bin in [begin, end) of one azimuth whose intensity passes
/// z_min; `intensity_at(bin)` returns the bin's intensity, `usable(bin)` may veto a bin
/// (PCL path: non-finite point or closer than min_distance). `top` is cleared first and
/// holds the azimuth's kept bins afterwards.
template <typename Intensity, typename IntensityAt, typename Usable>
void kStrongestInRow(IntensityAt intensity_at, Usable usable, int begin, int end, Intensity z_min,
                     TopKBins<Intensity>& top) {
  top.clear();
  for (int b = begin; b < end; ++b) {
    const Intensity v = intensity_at(b);
    if (v >= z_min && usable(b)) top.offer(v, b);
  }
}

/// Fast kernel for 8-bit rows: same result as kStrongestInRow, with a SIMD pre-scan.
void kStrongestInRowU8(const std::uint8_t* row, int begin, int end, int z_min,
                       TopKBins<std::uint8_t>& top);

/// A kept bin of a scan.
struct PolarBin {
  int azimuth;  ///< the azimuth, a row of the PolarScan (0 .. num_azimuths - 1)
  int bin;      ///< the range bin in that row (0 .. num_bins - 1)
};
/// Throws cfear::Error unless k is within [1, 4096], z_min within [0, 255] and min_distance_m
/// within [0, 1000] m (the bounds of the configuration file, odometry/config_text.h).
void validateKStrongestParams(const KStrongestParams& params);

/// Applies the filter to a whole scan; bins come out azimuth by azimuth, nearest first. Both
/// this and kStrongestPoints throw cfear::Error (naming the scan) for a scan validatePolarScan
/// refuses or parameters validateKStrongestParams refuses: a NaN range or threshold would
/// otherwise reach a float-to-int cast.
std::vector<PolarBin> kStrongestBins(const PolarScan& scan, const KStrongestParams& params);

/// The kept bins as points (x = r cos(theta), y = r sin(theta) at the bin centre's range, the
/// raw intensity and the azimuth's time offset), in the same order. `points` is overwritten;
/// its capacity is reused.
void kStrongestPoints(const PolarScan& scan, const KStrongestParams& params, RadarPoints& points);

/// The buffers of the filter, kept by a caller that filters scan after scan (the odometry), so
/// that the per-scan loop allocates nothing once warm.
struct KStrongestScratch {
  TopKBins<std::uint8_t> top{0};  ///< one azimuth's strongest bins
  std::vector<int> bins;          ///< one azimuth's kept bins, in bin order
};
/// kStrongestPoints() with the caller's buffers: the same points, and no allocation once
/// `points` and `scratch` are warm. Throws as kStrongestBins().
void kStrongestPoints(const PolarScan& scan, const KStrongestParams& params, RadarPoints& points,
                      KStrongestScratch& scratch);

}  // namespace cfear
