#pragma once
// HashGridSearch: the core's exact 2-D neighbour search (cfear/features/hash_grid.h, the hash
// table of the 2024 paper) as a pcl::search::Search, so PCL users can plug it in wherever a
// pcl::search::Search<PointT>::Ptr is taken. Radar points and surface points are planar
// (z = 0), so z is ignored: distances are 2-D and squared, ties go to the lower index.
// Points that are not finite (pcl::isFinite) are not stored.
#include <pcl/common/point_tests.h>
#include <pcl/search/search.h>

#include <string>
#include <vector>

#include "cfear/features/hash_grid.h"

namespace cfear {

/// The core's exact 2-D neighbour search (HashGrid, the 2024 paper's hash table) as a
/// pcl::search::Search, for wherever PCL takes a pcl::search::Search<PointT>::Ptr. z is
/// ignored: distances are 2-D and squared, ties go to the lower index, and points that are
/// not finite are not stored. Queries are const and allocate per call, so several threads
/// may query one built search.
/// \tparam PointT any point type with x and y; the library is compiled for PointSurface,
/// PointRadar, pcl::PointXYZI and pcl::PointXYZ, others need PCL_NO_PRECOMPILE
template <typename PointT>
class HashGridSearch : public pcl::search::Search<PointT> {
 public:
  using Base = pcl::search::Search<PointT>;                      ///< the PCL interface
  using PointCloud = typename Base::PointCloud;                  ///< the searched cloud
  using PointCloudConstPtr = typename Base::PointCloudConstPtr;  ///< as setInputCloud() takes it
  using IndicesConstPtr = pcl::IndicesConstPtr;         ///< the searchable subset of the cloud
  using Ptr = std::shared_ptr<HashGridSearch<PointT>>;  ///< shared pointer to a search
  /// Shared pointer to a const search.
  using ConstPtr = std::shared_ptr<const HashGridSearch<PointT>>;

  /// The by-index and whole-cloud overloads of the base stay visible.
  using Base::getIndices;
  using Base::getInputCloud;
  using Base::nearestKSearch;
  using Base::radiusSearch;

  /// Square grid cells of cell_size_m metres; about the search radius is fastest. Throws
  /// std::invalid_argument unless it is > 0 and finite. Sorted results by default, unlike
  /// PCL's KdTree: the registration and the tests rely on a deterministic order (distance,
  /// then index).
  explicit HashGridSearch(double cell_size_m = 3.0, bool sorted_results = true);
  ~HashGridSearch() override = default;

  /// Rebuilds the grid if a cloud is set. Throws std::invalid_argument unless > 0 and finite.
  void setCellSize(double cell_size_m);
  /// The grid's cell size, metres.
  double getCellSize() const { return grid_.cellSize(); }

  /// Builds the grid in O(n). With indices, only those points are searchable; returned
  /// indices always refer to `cloud`. Out-of-range indices are ignored.
  void setInputCloud(const PointCloudConstPtr& cloud,
                     const IndicesConstPtr& indices = IndicesConstPtr()) override;

  /// Exact k nearest (2-D), always sorted by (squared distance, index); fewer than k if the
  /// cloud has fewer searchable points. A non-finite query finds nothing.
  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  /// All points with squared distance <= radius^2 (PCL's BruteForce rule; radius <= 0 finds
  /// nothing). With max_nn > 0 the max_nn nearest are kept, whether or not results are sorted.
  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override;

  /// The core's query, for callers that want no virtual call (HashGrid::nearestWithin): the
  /// nearest searchable point with squared 2-D distance <= radius^2 from (x, y), metres.
  /// True if there is one, with its cloud index and squared distance; false (index and
  /// sqr_distance untouched) if not, or for radius <= 0.
  bool nearestWithin(float x, float y, float radius, int& index, float& sqr_distance) const {
    return grid_.nearestWithin(x, y, radius, index, sqr_distance);
  }
  /// Calls f(index, sqr_distance) for every searchable point with squared 2-D distance <=
  /// radius^2 from (x, y), in storage order, not sorted (HashGrid::forEachWithin); index is
  /// the point's index in the cloud.
  /// \tparam F callable as f(int, float)
  template <typename F>
  void forEachWithin(float x, float y, float radius, F&& f) const {
    grid_.forEachWithin(x, y, radius, std::forward<F>(f));
  }

  std::size_t numPoints() const { return grid_.size(); }     ///< searchable points
  std::size_t numCells() const { return grid_.numCells(); }  ///< occupied grid cells

 protected:
  using Base::indices_;
  using Base::input_;
  using Base::sorted_results_;

 private:
  void build();
  static int copyOut(const std::vector<HashGrid::Neighbour>& found, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances);

  HashGrid grid_;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/hash_grid_search.hpp"
#endif
