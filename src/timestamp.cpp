#include "cfear/timestamp.h"

#include "cfear/error.h"

namespace cfear {

void requirePlausibleTimestamp_us(std::int64_t t_us, const std::string& where) {
  if (!isPlausibleTimestamp_us(t_us))
    throw Error(where, "timestamp " + std::to_string(t_us) +
                           " us is outside +-2^53 us (about 285 years around 1970)");
}

}  // namespace cfear
