#include "cfear/registration/association.h"

#include <cmath>

#include "cfear/angles.h"
#include "cfear/registration/correspondence_weight.h"

namespace cfear {

void Association::clear() {
  terms.clear();
  matches.clear();
  normal_scatter.setZero();
}

namespace {

// The search's answer for the query (x, y, radius) from what `last` knows, if it knows enough:
// true with `found`, `index`, `sqr_distance` set as nearestWithin would set them (and `last`
// brought up to date). Float distances are off by about 1e-7 relative; every test below has a
// margin of 1e-4 relative, so rounding cannot change an answer.
bool answerFromMemory(AssociationMemory::Query& last, const FeatureIndex::NeighbourLists& lists,
                      float x, float y, float radius, bool& found, int& index,
                      float& sqr_distance) {
  const int j = last.nearest;
  if (j >= 0 && lists.begin) {
    // The last nearest point's distance, computed as the search computes it.
    const float dx = lists.x_m[j] - x, dy = lists.y_m[j] - y;
    const float d2 = dx * dx + dy * dy;
    // A point farther than 2 d from j is farther than d from the query: only the listed
    // neighbours up to 2 d can be nearer, and the lists are complete up to reach_m.
    const double bound_m = 2 * std::sqrt(static_cast<double>(d2)) * (1 + 1e-4);
    bool nearest = bound_m < lists.reach_m * (1 - 1e-4);
    for (std::uint32_t n = lists.begin[j]; nearest && n < lists.begin[j + 1]; ++n) {
      if (lists.distance_m[n] > bound_m) break;
      const int o = lists.neighbour[n];
      const float ox = lists.x_m[o] - x, oy = lists.y_m[o] - y;
      const float o2 = ox * ox + oy * oy;
      nearest = o2 > d2 || (o2 == d2 && o > j);  // the search's tie rule: the lower index
    }
    if (nearest) {
      found = d2 <= radius * radius;  // the search's own test, in float
      index = j;
      sqr_distance = d2;
      last = {x, y, std::sqrt(d2), j};
      return true;
    }
  }
  // No feature nearer than last.empty_m to the last point: none within a disc inside that one.
  const double dx = static_cast<double>(x) - last.x_m, dy = static_cast<double>(y) - last.y_m;
  if (!(std::sqrt(dx * dx + dy * dy) + radius < last.empty_m * (1 - 1e-4))) return false;
  found = false;
  return true;
}

}  // namespace

void associate(const std::vector<SurfaceFeature>& source,
               const std::vector<KeyframeView>& keyframes,
               const std::vector<const std::vector<TargetFeature>*>& targets,
               const Eigen::Vector3d& x, double radius_m, const RegistrationParams& params,
               Association& out, AssociationMemory* memory) {
  out.clear();
  const std::size_t num_keyframes = keyframes.size();
  const bool recall = memory && memory->keyframes == num_keyframes &&
                      memory->queries.size() == source.size() * num_keyframes;
  if (memory && !recall) {
    memory->queries.resize(source.size() * num_keyframes);
    memory->keyframes = num_keyframes;
  }
  // Each keyframe's inverse rotation and neighbour lists once per association, not once per
  // query (for the first kMaxCached keyframes; more are computed per query, or searched).
  constexpr std::size_t kMaxCached = 32;
  Eigen::Matrix2d keyframe_inverse[kMaxCached];
  FeatureIndex::NeighbourLists lists[kMaxCached];
  for (std::size_t k = 0; k < num_keyframes && k < kMaxCached; ++k) {
    keyframe_inverse[k] = Se2{0, 0, -keyframes[k].pose.yaw_rad}.rotation();
    if (recall) lists[k] = keyframes[k].index->neighbourLists();
  }
  const float radius = static_cast<float>(radius_m);
  const double cos_gate = std::cos(radiansFromDegrees(params.normal_gate_deg));
  const Eigen::Matrix2d R = Se2{0, 0, x(2)}.rotation();
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d mu_w = R * source[i].mean + x.head<2>();
    const Eigen::Vector2d n_w = R * source[i].normal;
    for (std::size_t k = 0; k < keyframes.size(); ++k) {
      // The query in the keyframe's own frame, where its index lives.
      const Se2& pose = keyframes[k].pose;
      const Eigen::Matrix2d RkT =
          k < kMaxCached ? keyframe_inverse[k] : Se2{0, 0, -pose.yaw_rad}.rotation();
      const Eigen::Vector2d q = RkT * (mu_w - pose.translation());
      const float qx = static_cast<float>(q.x()), qy = static_cast<float>(q.y());
      int j = -1;
      float d2 = 0;
      bool found = false;
      AssociationMemory::Query* last = memory ? &memory->queries[i * num_keyframes + k] : nullptr;
      if (recall && k < kMaxCached &&
          answerFromMemory(*last, lists[k], qx, qy, radius, found, j, d2)) {
        ++memory->remembered;
      } else {
        found = keyframes[k].index->nearestWithin(qx, qy, radius, j, d2);
        if (memory) {
          ++memory->searched;
          *last = found ? AssociationMemory::Query{qx, qy, std::sqrt(d2), j}
                        : AssociationMemory::Query{qx, qy, radius, -1};
        }
      }
      if (!found) continue;
      const TargetFeature& t = (*targets[k])[j];
      const double alignment = n_w.dot(t.normal);
      if (alignment <= cos_gate) continue;
      const double w = params.similarity_weights
                           ? similarityWeight(source[i], (*keyframes[k].features)[j], alignment)
                           : 1.0;
      out.terms.push_back({source[i].mean, t.mean, t.normal, t.information, w});
      out.matches.push_back({static_cast<int>(i), static_cast<int>(k), j});
      out.normal_scatter += t.normal * t.normal.transpose();
    }
  }
}

}  // namespace cfear
