#pragma once
// Template bodies of cfear::HashGridSearch (see hash_grid_search.h).
#include "cfear/pcl/hash_grid_search.h"

namespace cfear {

template <typename PointT>
HashGridSearch<PointT>::HashGridSearch(double cell_size_m, bool sorted_results)
    : Base("HashGridSearch", sorted_results), grid_(cell_size_m) {}

template <typename PointT>
void HashGridSearch<PointT>::setCellSize(double cell_size_m) {
  grid_.setCellSize(cell_size_m);
  if (input_) build();
}

template <typename PointT>
void HashGridSearch<PointT>::setInputCloud(const PointCloudConstPtr& cloud,
                                           const IndicesConstPtr& indices) {
  Base::setInputCloud(cloud, indices);
  build();
}

template <typename PointT>
void HashGridSearch<PointT>::build() {
  std::vector<HashGrid::Point> points;
  if (input_) {
    const PointCloud& cloud = *input_;
    const std::size_t candidates = indices_ ? indices_->size() : cloud.size();
    points.reserve(candidates);
    for (std::size_t t = 0; t < candidates; ++t) {
      const pcl::index_t id = indices_ ? (*indices_)[t] : static_cast<pcl::index_t>(t);
      if (id < 0 || static_cast<std::size_t>(id) >= cloud.size()) continue;
      const PointT& p = cloud[id];
      if (pcl::isFinite(p)) points.push_back({p.x, p.y, static_cast<int>(id)});
    }
  }
  grid_.build(points);
}

template <typename PointT>
int HashGridSearch<PointT>::copyOut(const std::vector<HashGrid::Neighbour>& found,
                                    pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) {
  k_indices.resize(found.size());
  k_sqr_distances.resize(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    k_indices[i] = found[i].index;
    k_sqr_distances[i] = found[i].sqr_distance;
  }
  return static_cast<int>(found.size());
}

template <typename PointT>
int HashGridSearch<PointT>::nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                                           std::vector<float>& k_sqr_distances) const {
  std::vector<HashGrid::Neighbour> found;  // per call: PCL users query from several threads
  grid_.nearestK(point.x, point.y, k, found);
  return copyOut(found, k_indices, k_sqr_distances);
}

template <typename PointT>
int HashGridSearch<PointT>::radiusSearch(const PointT& point, double radius,
                                         pcl::Indices& k_indices,
                                         std::vector<float>& k_sqr_distances,
                                         unsigned int max_nn) const {
  std::vector<HashGrid::Neighbour> found;
  grid_.withinRadius(point.x, point.y, radius, max_nn, sorted_results_, found);
  return copyOut(found, k_indices, k_sqr_distances);
}

}  // namespace cfear
