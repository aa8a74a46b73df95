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
// GridNormalEstimation computes them; PointSurface clouds are used as they are. How each
// setting of pcl::Registration, ICP and NDT maps: docs/pcl.md. With keyframes, the union of
// their clouds in the world frame (what getFitnessScore and the visualisation need) is
// assembled only when one of them asks for it.
#include <pcl/registration/registration.h>

#include <memory>
#include <vector>

#include "cfear/features/surface_feature.h"
#include "cfear/pcl/lazy_kdtree.h"
#include "cfear/pcl/point_types.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "cfear/registration/slide_along.h"

namespace cfear {

/// CFEAR's point-to-distribution registration (docs/method.md, step 4) as a pcl::Registration.
///
/// Swap the type name of a pcl::IterativeClosestPoint or pcl::NormalDistributionsTransform
/// for this class and the rest of the code stays: the settings of both map as docs/pcl.md
/// tables them (honoured, mapped to what, or ignored with a warning once). Any PCL point type
/// with x, y and z works (intensity weights the surface points when the type has it); the
/// library is compiled for PointXYZ, PointXYZI, PointXYZINormal, PointNormal, PointXYZRGB and
/// the project's PointRadar and PointSurface, other types take the header-only path (define
/// PCL_NO_PRECOMPILE, or include cfear/pcl/impl/point_to_distribution_registration.hpp).
/// \tparam PointSource the scan's point type
/// \tparam PointTarget the target's (keyframes') point type
template <typename PointSource, typename PointTarget>
class PointToDistributionRegistration : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;  ///< the PCL interface
  using typename Base::Matrix4;
  using PointCloudSource = typename Base::PointCloudSource;  ///< the scan's cloud
  using PointCloudTarget = typename Base::PointCloudTarget;  ///< a target's (keyframe's) cloud
  /// A target cloud as setInputTarget() and addKeyframe() take it.
  using PointCloudTargetConstPtr = typename Base::PointCloudTargetConstPtr;
  /// The source cloud as setInputSource() takes it.
  using PointCloudSourceConstPtr = typename Base::PointCloudSourceConstPtr;
  /// Shared pointer to a registration.
  using Ptr = std::shared_ptr<PointToDistributionRegistration<PointSource, PointTarget>>;
  /// Shared pointer to a const registration.
  using ConstPtr = std::shared_ptr<const PointToDistributionRegistration<PointSource, PointTarget>>;
  /// As pcl::Registration's; addCorrespondenceRejector() refuses them.
  using CorrespondenceRejectorPtr = typename Base::CorrespondenceRejectorPtr;
  /// As pcl::Registration's; setCorrespondenceEstimation() refuses them.
  using CorrespondenceEstimationPtr = typename Base::CorrespondenceEstimationPtr;
  /// As pcl::Registration's; setTransformationEstimation() refuses them.
  using TransformationEstimationPtr = typename Base::TransformationEstimationPtr;

  /// How the keyframes' surface points are looked up.
  enum class NeighbourSearch {
    kHashGrid,  ///< the core's hash grid (docs/method.md, step 4, association), the default
    kKdTree     ///< FLANN's k-d tree
  };

  /// With the defaults of docs/method.md (RegistrationParams, SurfaceFeatureParams).
  PointToDistributionRegistration();
  ~PointToDistributionRegistration() override;

  /// All registration settings at once; the pcl::Registration setters change the same values.
  void setRegistrationParams(const RegistrationParams& params);
  /// The settings align() uses, including what the pcl::Registration setters changed.
  RegistrationParams getRegistrationParams() const;
  /// How the surface points of plain (non-PointSurface) clouds are computed.
  void setFeatureParams(const SurfaceFeatureParams& params) { feature_params_ = params; }
  /// How the surface points of plain clouds are computed.
  const SurfaceFeatureParams& getFeatureParams() const { return feature_params_; }
  /// The hash grid (default) or FLANN's k-d tree for the keyframe lookups; applies to
  /// keyframes added afterwards.
  void setNeighbourSearch(NeighbourSearch search) { search_ = search; }

  /// NDT's voxel side, mapped to the grid of the surface points (metres, default 3;
  /// SurfaceFeatureParams::grid_resolution_m). Applies to clouds whose surface points are
  /// computed afterwards (the single target's at the next align()).
  void setResolution(float resolution_m) { feature_params_.grid_resolution_m = resolution_m; }
  /// The grid of the surface points, metres.
  float getResolution() const { return static_cast<float>(feature_params_.grid_resolution_m); }
  /// NDT's More-Thuente step: ignored (Levenberg-Marquardt needs no line search); kept so
  /// an NDT user's code compiles, with a warning once if set.
  void setStepSize(double step_size);
  /// What setStepSize() was given (PCL NDT's default 0.1 otherwise).
  double getStepSize() const { return step_size_; }
  /// NDT's outlier ratio (PCL spells it so): ignored, the Huber or Cauchy loss weighs
  /// outliers down; kept with a warning once if set.
  void setOulierRatio(double ratio);
  /// What setOulierRatio() was given (PCL NDT's default 0.55 otherwise).
  double getOulierRatio() const { return outlier_ratio_; }
  /// NDT's name for the iterations of the last align() (as getNrIterations() elsewhere):
  /// the outer, re-association iterations.
  int getFinalNumIteration() const { return nr_iterations_; }
  /// ICP's reciprocal correspondences: ignored (a surface point matches one keyframe point
  /// per keyframe, with weights), with a warning once if set to true.
  void setUseReciprocalCorrespondences(bool use);
  /// What setUseReciprocalCorrespondences() was given.
  bool getUseReciprocalCorrespondences() const { return reciprocal_; }

  /// Refused: CFEAR weighs its correspondences itself (loss and similarity weights), so a
  /// rejector is not used; a warning once names it. (One added through a pcl::Registration
  /// pointer is reported at align() the same way.)
  void addCorrespondenceRejector(const CorrespondenceRejectorPtr& rejector);
  /// Refused as addCorrespondenceRejector(): the association is CFEAR's, with a warning once.
  void setCorrespondenceEstimation(const CorrespondenceEstimationPtr& estimation);
  /// Refused as addCorrespondenceRejector(): the solver is CFEAR's, with a warning once.
  void setTransformationEstimation(const TransformationEstimationPtr& estimation);

  /// Slide a weakly constrained registration along its weak direction on the clouds' own
  /// points (docs/method.md M16-M18; off by default here, on in the odometry), against the
  /// newest RegistrationParams::slide_keyframes keyframes. Give clouds of one point per
  /// echo (the odometry uses each azimuth's peaks) rather than k-strongest clouds.
  void setSlideAlong(bool slide) { slide_along_ = slide; }
  /// Whether weak registrations slide along.
  bool getSlideAlong() const { return slide_along_; }
  /// The slide behind the last align(): found is false when none ran or none was clear.
  const SlideResult& getSlideResult() const { return slide_result_; }

  /// A single target, at identity (as PCL users expect); clears the keyframes. An empty or
  /// null cloud is taken too (pcl::Registration keeps its previous cloud then, and the next
  /// align() would register to it): align() then reports invalid input.
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override;
  /// As pcl::Registration's, but an empty or null cloud replaces the previous source too.
  /// setIndices() then selects the source points registered (as in PCL's registrations).
  void setInputSource(const PointCloudSourceConstPtr& cloud) override;
  /// Several targets at fixed poses T_world_keyframe: the source is registered to all
  /// (the scan-to-multi-keyframe problem, the 2024 paper's eq. (1)).
  void addKeyframe(const PointCloudTargetConstPtr& cloud, const Eigen::Matrix4f& pose);
  /// Removes every keyframe (and the single target).
  void clearKeyframes();
  /// Drops the oldest keyframe (the keyframe FIFO of the odometry).
  void removeOldestKeyframe();
  /// The keyframes now held (1 after setInputTarget() and an align()).
  std::size_t getNumberOfKeyframes() const { return keyframes_.size(); }

  /// align() as in pcl::Registration, from the identity.
  void align(PointCloudSource& output) { align(output, Matrix4::Identity()); }
  /// align() as in pcl::Registration; also reports empty or missing clouds (which the base
  /// class refuses before any work) as invalid input, with the guess as the result.
  /// Non-finite points are skipped, as PCL's registrations skip them in clouds that are not
  /// dense; a cloud without a finite point is invalid input. Work is in the x-y plane: z,
  /// roll and pitch of the guess are returned unchanged.
  void align(PointCloudSource& output, const Matrix4& guess);

  /// Why the last align() stopped.
  StopReason getStopReason() const { return result_.reason; }
  /// Everything the last align() found (pose, covariance, iterations, correspondences).
  const RegistrationResult& getResult() const { return result_; }
  /// The 3x3 covariance of (x, y, yaw) of the last align().
  Eigen::Matrix3d getCovariance() const { return result_.covariance; }
  /// Whether the k-d tree behind getFitnessScore() has been built (only on demand).
  bool isFitnessTreeBuilt() const { return lazy_tree_->isBuilt(); }
  /// Whether the union of the keyframes has been assembled (only for getFitnessScore() or a
  /// visualisation callback).
  bool isMergedTargetBuilt() const { return merged_target_ != nullptr; }
  /// The surface points the last align() used for the source.
  const std::vector<SurfaceFeature>& getSourceFeatures() const { return source_features_; }

 protected:
  using Base::converged_;
  using Base::corr_dist_threshold_;
  using Base::correspondence_estimation_;
  using Base::correspondence_rejectors_;
  using Base::euclidean_fitness_epsilon_;
  using Base::final_transformation_;
  using Base::indices_;
  using Base::inlier_threshold_;
  using Base::input_;
  using Base::max_iterations_;
  using Base::nr_iterations_;
  using Base::ransac_iterations_;
  using Base::reg_name_;
  using Base::source_cloud_updated_;
  using Base::target_;
  using Base::target_cloud_updated_;
  using Base::transformation_;
  using Base::transformation_epsilon_;
  using Base::transformation_estimation_;
  using Base::transformation_rotation_epsilon_;
  using Base::update_visualizer_;

  /// The registration behind align() (pcl::Registration's hook): invalid input is reported,
  /// never thrown.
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
  // The slide of a weak result_ on the source's points (setSlideAlong).
  void slideIfWeak(const PointCloudSource& source, const RegistrationParams& params);
  // A setting this class does not use: one PCL_WARN per instance and setting, never silence.
  void warnIgnoredOnce(unsigned bit, const char* what) const;
  void warnIgnoredBaseSettings() const;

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
  double step_size_ = 0.1, outlier_ratio_ = 0.55;
  bool reciprocal_ = false;
  bool slide_along_ = false;
  SlideResult slide_result_;
  SlideScratch slide_scratch_;
  // Bits of the settings already warned about; mutable so a const getter that meets an ignored
  // setting can warn once (the warning is a side effect, not state the results depend on).
  mutable unsigned warned_ = 0;
};

}  // namespace cfear

#ifdef PCL_NO_PRECOMPILE
#include "cfear/pcl/impl/point_to_distribution_registration.hpp"
#endif
