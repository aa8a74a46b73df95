#pragma once
// PointToDistributionRegistration: CFEAR's registration as a drop-in pcl::Registration, a thin
// adapter over the core's cfear::registerToKeyframes (the odometry's own solver).
//
//   cfear::PointToDistributionRegistration<pcl::PointXYZI, pcl::PointXYZI> reg;  // was ICP
//   reg.setInputSource(scan);
//   reg.setInputTarget(previous_scan);
//   reg.align(aligned, guess);
//   if (reg.hasConverged()) use(reg.getFinalTransformation());
//
// Plain clouds (PointXYZI, PointRadar, ...) get their surface points computed as
// GridNormalEstimation computes them; PointSurface clouds are used as they are; addKeyframe()
// registers against several targets at fixed poses (the scan-to-multi-keyframe problem of the
// 2024 paper's eq. (1), docs/method.md, step 4). Base settings map as follows:
//   setMaximumIterations        outer (re-association) iterations, default 8
//   setMaxCorrespondenceDistance association radius after the first iteration; the whole
//                               radius schedule scales with it (first 2x, fine 0.75x)
//   setTransformationEpsilon    squared translation change that ends the outer loop
//   setEuclideanFitnessEpsilon  relative cost decrease that ends the loops
//   getFitnessScore             as in PCL (mean squared nearest distance), with a k-d tree
//                               over all keyframes that is built only when it is called
//   registerVisualizationCallback  called after each outer iteration with all keyframes
// With keyframes, the union of their clouds in the world frame (what getFitnessScore and the
// visualisation need) is assembled only when one of them asks for it.
// Work is in the x-y plane: z, roll and pitch of the guess are returned unchanged.
#include <pcl/registration/registration.h>

#include <memory>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pcl/lazy_kdtree.h"
#include "cfear/pcl/point_types.h"
#include "cfear/registration/scan_to_keyframes.h"

namespace cfear {

template <typename PointSource, typename PointTarget>
class PointToDistributionRegistration : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;
  using typename Base::Matrix4;
  using PointCloudSource = typename Base::PointCloudSource;
  using PointCloudTarget = typename Base::PointCloudTarget;
  using PointCloudTargetConstPtr = typename Base::PointCloudTargetConstPtr;
  using PointCloudSourceConstPtr = typename Base::PointCloudSourceConstPtr;
  using Ptr = std::shared_ptr<PointToDistributionRegistration<PointSource, PointTarget>>;
  using ConstPtr = std::shared_ptr<const PointToDistributionRegistration<PointSource, PointTarget>>;

  enum class NeighbourSearch { kHashGrid, kKdTree };

  PointToDistributionRegistration();
  ~PointToDistributionRegistration() override;

  void setRegistrationParams(const RegistrationParams& params);
  RegistrationParams getRegistrationParams() const;
  // Surface points of plain (non-PointSurface) clouds.
  void setFeatureParams(const SurfaceFeatureParams& params) { feature_params_ = params; }
  const SurfaceFeatureParams& getFeatureParams() const { return feature_params_; }
  // The hash grid (default) or FLANN's k-d tree for the keyframe lookups; applies to
  // keyframes added afterwards.
  void setNeighbourSearch(NeighbourSearch search) { search_ = search; }

  // A single target, at identity (as PCL users expect); clears the keyframes. An empty or
  // null cloud is taken too (pcl::Registration keeps its previous cloud then, and the next
  // align() would register to it): align() then reports invalid input.
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override;
  // As pcl::Registration's, but an empty or null cloud replaces the previous source too.
  void setInputSource(const PointCloudSourceConstPtr& cloud) override;
  // Several targets at fixed poses T_world_keyframe: the source is registered to all.
  void addKeyframe(const PointCloudTargetConstPtr& cloud, const Eigen::Matrix4f& pose);
  void clearKeyframes();
  // Drops the oldest keyframe (the keyframe FIFO of the odometry).
  void removeOldestKeyframe();
  std::size_t getNumberOfKeyframes() const { return keyframes_.size(); }

  // align() as in pcl::Registration; these also report empty or missing clouds (which the
  // base class refuses before any work) as invalid input, with the guess as the result.
  // Non-finite points are skipped, as PCL's registrations skip them in clouds that are not
  // dense; a cloud without a finite point is invalid input.
  void align(PointCloudSource& output) { align(output, Matrix4::Identity()); }
  void align(PointCloudSource& output, const Matrix4& guess);

  // After align(): why it stopped, the 3x3 covariance of (x, y, yaw), and more.
  StopReason getStopReason() const { return result_.reason; }
  const RegistrationResult& getResult() const { return result_; }
  Eigen::Matrix3d getCovariance() const { return result_.covariance; }
  // Whether the k-d tree behind getFitnessScore() has been built (only on demand).
  bool isFitnessTreeBuilt() const { return lazy_tree_->isBuilt(); }
  // Whether the union of the keyframes has been assembled (only for getFitnessScore() or a
  // visualisation callback).
  bool isMergedTargetBuilt() const { return merged_target_ != nullptr; }
  // The surface points the last align() used for the source.
  const std::vector<SurfaceFeature>& getSourceFeatures() const { return source_features_; }

 protected:
  using Base::converged_;
  using Base::corr_dist_threshold_;
  using Base::euclidean_fitness_epsilon_;
  using Base::final_transformation_;
  using Base::input_;
  using Base::max_iterations_;
  using Base::nr_iterations_;
  using Base::reg_name_;
  using Base::source_cloud_updated_;
  using Base::target_;
  using Base::target_cloud_updated_;
  using Base::transformation_;
  using Base::transformation_epsilon_;
  using Base::update_visualizer_;

  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

 private:
  struct Keyframe;
  // pcl::Registration needs a target; with keyframes it holds the newest keyframe's cloud,
  // and the lazy k-d tree asks mergedTarget() for the union when it is first queried.
  std::unique_ptr<Keyframe> makeKeyframe(const PointCloudTargetConstPtr& cloud,
                                         const Eigen::Matrix4f& pose) const;
  void keyframesChanged();
  typename PointCloudTarget::ConstPtr mergedTarget();
  // The surface points of a cloud; for a cloud of surface points, also the cloud index of
  // each (non-finite points are left out).
  template <typename PointT>
  void extractFeatures(const pcl::PointCloud<PointT>& cloud, std::vector<SurfaceFeature>& features,
                       std::vector<int>& point_of_feature) const;

  RegistrationParams params_;
  SurfaceFeatureParams feature_params_;
  NeighbourSearch search_ = NeighbourSearch::kHashGrid;
  std::vector<std::unique_ptr<Keyframe>> keyframes_;
  bool single_target_ = false;
  bool keyframes_from_target_valid_ = false;
  typename PointCloudTarget::ConstPtr merged_target_;
  std::vector<SurfaceFeature> source_features_;
  std::vector<int> source_point_of_feature_;
  RegistrationResult result_;
  typename LazyKdTree<PointTarget>::Ptr lazy_tree_;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/point_to_distribution_registration.hpp"
#endif
