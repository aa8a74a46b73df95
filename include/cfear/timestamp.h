#pragma once
// Timestamps are integer microseconds since the Unix epoch (std::int64_t). Every reader
// accepts only |t| <= 2^53 us, about 285 years either side of 1970: any two accepted stamps
// can then be subtracted, averaged and converted to double exactly, so no arithmetic on
// them overflows (a scan claiming azimuth stamps near the int64 limits is refused at read).
#include <cstdint>

namespace cfear {

constexpr std::int64_t kMaxAbsTimestamp_us = std::int64_t{1} << 53;

constexpr bool isPlausibleTimestamp_us(std::int64_t t_us) {
  return t_us >= -kMaxAbsTimestamp_us && t_us <= kMaxAbsTimestamp_us;
}

// MulRan's nanosecond stamps: |t| < 2^62 ns (about 146 years around 1970), so that the
// difference of any two fits in int64.
constexpr std::int64_t kMaxAbsTimestamp_ns = (std::int64_t{1} << 62) - 1;
constexpr bool isPlausibleTimestamp_ns(std::int64_t t_ns) {
  return t_ns >= -kMaxAbsTimestamp_ns && t_ns <= kMaxAbsTimestamp_ns;
}

}  // namespace cfear
