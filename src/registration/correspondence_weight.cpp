#include "cfear/registration/correspondence_weight.h"

#include <algorithm>

namespace cfear {

double similarity(double a, double b) { return a + b > 0 ? 2.0 * std::min(a, b) / (a + b) : 0.0; }

double similarityWeight(const SurfaceFeature& source, const SurfaceFeature& target,
                        double alignment) {
  return similarity(source.num_points, target.num_points) + std::max(alignment, 0.0) +
         similarity(source.planarity, target.planarity);
}

}  // namespace cfear
