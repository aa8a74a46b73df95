#pragma once
// A pcl::search::KdTree that builds its FLANN index on the first query instead of in
// setInputCloud(). pcl::Registration::align() hands every new target to its search tree;
// PointToDistributionRegistration searches with its own hash grid, so the FLANN tree would
// be built for nothing on each align. With this one the cost is paid only if a user calls
// getFitnessScore(), which queries the tree. A cloud provider, when set, supplies the cloud
// to index at that moment instead of the one given to setInputCloud() (the union of the
// keyframes, which is then assembled only on demand too).
#include <pcl/search/kdtree.h>

#include <functional>

namespace cfear {

template <typename PointT>
class LazyKdTree : public pcl::search::KdTree<PointT> {
 public:
  using Base = pcl::search::KdTree<PointT>;
  using PointCloudConstPtr = typename Base::PointCloudConstPtr;
  using Ptr = std::shared_ptr<LazyKdTree<PointT>>;
  using CloudProvider = std::function<PointCloudConstPtr()>;

  LazyKdTree() : Base(true) {}
  void setInputCloud(const PointCloudConstPtr& cloud,
                     const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override {
    pending_cloud_ = cloud;
    pending_indices_ = indices;
    built_ = false;
  }
  // Empty: index the cloud of setInputCloud().
  void setCloudProvider(CloudProvider provider) {
    provider_ = std::move(provider);
    built_ = false;
  }
  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    build();
    return Base::nearestKSearch(point, k, k_indices, k_sqr_distances);
  }
  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override {
    build();
    return Base::radiusSearch(point, radius, k_indices, k_sqr_distances, max_nn);
  }
  bool isBuilt() const { return built_; }

 private:
  void build() const {
    if (built_) return;
    const PointCloudConstPtr cloud = provider_ ? provider_() : pending_cloud_;
    if (!cloud) return;
    // Why the cast: PCL declares the searches const, and the index is built inside the first
    // one. The index is a cache (building it changes no result), and the object is not const
    // where it is made (make_shared in the registration), so the cast is defined. Like PCL's own
    // trees, a LazyKdTree is not for concurrent first queries from several threads.
    auto* self = const_cast<LazyKdTree*>(this);
    self->Base::setInputCloud(cloud, provider_ ? pcl::IndicesConstPtr() : pending_indices_);
    self->built_ = true;
  }
  PointCloudConstPtr pending_cloud_;
  pcl::IndicesConstPtr pending_indices_;
  CloudProvider provider_;
  bool built_ = false;
};

}  // namespace cfear
