#pragma once
#include <pcl/common/transforms.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "cfear/pcl/impl/grid_normal_estimation.hpp"
#include "cfear/pcl/impl/point_fields.hpp"
#include "cfear/pcl/point_to_distribution_registration.h"
#include "cfear/pcl/surface_cloud.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/weak_slide.h"

namespace cfear {
namespace detail {

// The keyframe lookups with FLANN's k-d tree, the alternative to the core's hash grid.
class KdTreeFeatureIndex : public FeatureIndex {
 public:
  explicit KdTreeFeatureIndex(const std::vector<SurfaceFeature>& features) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr means(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& f : features) means->push_back(pcl::PointXYZ(f.mean.x(), f.mean.y(), 0.0f));
    tree_.setInputCloud(means);
  }
  bool nearestWithin(float x, float y, float radius, int& index,
                     float& sqr_distance) const override {
    pcl::PointXYZ q(x, y, 0.0f);
    if (tree_.radiusSearch(q, radius, indices_, distances_, 1) == 0) return false;
    index = indices_[0];
    sqr_distance = distances_[0];
    return true;
  }

 private:
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  // The search's result buffers, kept so that the association's millions of queries allocate
  // nothing; mutable because FeatureIndex::nearestWithin is const (it changes no result). One
  // registration uses an index from one thread at a time.
  mutable pcl::Indices indices_;
  mutable std::vector<float> distances_;
};

// The planar part of PCL's float transforms.
inline Se2 planarOf(const Eigen::Matrix4f& T) { return Se2::fromMatrix(T.cast<double>()); }

template <typename PointT>
bool finitePoint(const PointT& p) {
  if constexpr (std::is_same_v<PointT, PointSurface>) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
           std::isfinite(p.normal_x) && std::isfinite(p.normal_y) && std::isfinite(p.cov[0]) &&
           std::isfinite(p.cov[1]) && std::isfinite(p.cov[2]) && std::isfinite(p.cov[3]);
  } else {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }
}

template <typename PointT>
bool anyFinite(const pcl::PointCloud<PointT>& cloud) {
  for (const auto& p : cloud)
    if (finitePoint(p)) return true;
  return false;
}

// Transforms a cloud; surface points also get their normal and covariance rotated.
template <typename PointT>
void transformCloud(const pcl::PointCloud<PointT>& in, pcl::PointCloud<PointT>& out,
                    const Eigen::Matrix4f& T) {
  if constexpr (std::is_same_v<PointT, PointSurface>) {
    transformSurfaceCloud(in, out, T);
  } else {
    pcl::transformPointCloud(in, out, T);
  }
}

// A cloud's finite points in the plane, as the slide scores them (intensity when it has one).
template <typename PointT>
RadarPoints radarPointsOf(const pcl::PointCloud<PointT>& cloud) {
  RadarPoints points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) {
    if (!finitePoint(p)) continue;
    RadarPoint q;
    q.x_m = p.x;
    q.y_m = p.y;
    if constexpr (HasIntensity<PointT>::value) q.intensity = p.intensity;
    points.push_back(q);
  }
  return points;
}

// The settings of pcl::Registration, ICP and NDT that this class does not use, one bit each
// for warnIgnoredOnce.
enum IgnoredSetting : unsigned {
  kStepSize = 1u << 0,
  kOutlierRatio = 1u << 1,
  kReciprocal = 1u << 2,
  kRejector = 1u << 3,
  kCorrespondenceEstimation = 1u << 4,
  kTransformationEstimation = 1u << 5,
  kRansac = 1u << 6,
};

// What each warning says; the refusing setters and align() (for what was set through a
// pcl::Registration pointer) say the same.
constexpr const char* kRejectorsRefused =
    "correspondence rejectors are refused and not used: CFEAR weighs its correspondences itself "
    "(robust loss and similarity weights)";
constexpr const char* kCorrespondenceEstimationRefused =
    "a correspondence estimation is refused and not used: the association is CFEAR's (nearest "
    "surface point within the radius schedule)";
constexpr const char* kTransformationEstimationRefused =
    "a transformation estimation is refused and not used: the solver is CFEAR's "
    "(Levenberg-Marquardt over point-to-distribution costs)";

}  // namespace detail

template <typename PointSource, typename PointTarget>
struct PointToDistributionRegistration<PointSource, PointTarget>::Keyframe {
  PointCloudTargetConstPtr cloud;
  Eigen::Matrix4f pose;
  std::vector<SurfaceFeature> features;
  std::vector<int> point_of_feature;  // for a cloud of surface points: its finite ones
  std::unique_ptr<FeatureIndex> index;
  std::unique_ptr<PointField> slide_field;  // its points for the slide, drawn when first needed
};

template <typename PointSource, typename PointTarget>
PointToDistributionRegistration<PointSource, PointTarget>::PointToDistributionRegistration() {
  reg_name_ = "PointToDistributionRegistration";
  lazy_tree_.reset(new LazyKdTree<PointTarget>);
  this->setSearchMethodTarget(lazy_tree_);
  setRegistrationParams(RegistrationParams());
}

template <typename PointSource, typename PointTarget>
PointToDistributionRegistration<PointSource, PointTarget>::~PointToDistributionRegistration() =
    default;

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setRegistrationParams(
    const RegistrationParams& params) {
  params_ = params;
  // The settings PCL users already call are the base class's members; keep them the truth.
  max_iterations_ = params.max_outer_iterations;
  corr_dist_threshold_ = params.radius_m;
  euclidean_fitness_epsilon_ = params.relative_cost_epsilon;
  transformation_epsilon_ = params.translation_epsilon_m * params.translation_epsilon_m;
}

template <typename PointSource, typename PointTarget>
RegistrationParams
PointToDistributionRegistration<PointSource, PointTarget>::getRegistrationParams() const {
  RegistrationParams p = params_;
  p.max_outer_iterations = max_iterations_;
  // setMaxCorrespondenceDistance scales the whole radius schedule (4 / 2 / 1.5 m at 2 m).
  const double scale = corr_dist_threshold_ / params_.radius_m;
  p.radius_m = corr_dist_threshold_;
  p.first_radius_m = params_.first_radius_m * scale;
  p.fine_radius_m = params_.fine_radius_m * scale;
  p.relative_cost_epsilon = euclidean_fitness_epsilon_;
  p.translation_epsilon_m = std::sqrt(std::max(transformation_epsilon_, 0.0));
  // PCL's rotation epsilon is the cosine of the smallest rotation that goes on (ICP's
  // convergence criteria): 0, its default, keeps ours.
  if (transformation_rotation_epsilon_ > 0 && transformation_rotation_epsilon_ <= 1)
    p.rotation_epsilon_rad = std::acos(transformation_rotation_epsilon_);
  return p;
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::warnIgnoredOnce(
    unsigned bit, const char* what) const {
  if (warned_ & bit) return;
  warned_ |= bit;
  PCL_WARN("[cfear::%s] %s\n", reg_name_.c_str(), what);
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setStepSize(double step_size) {
  step_size_ = step_size;
  warnIgnoredOnce(detail::kStepSize,
                  "setStepSize is ignored: Levenberg-Marquardt takes no line-search step");
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setOulierRatio(double ratio) {
  outlier_ratio_ = ratio;
  warnIgnoredOnce(detail::kOutlierRatio,
                  "setOulierRatio is ignored: the Huber or Cauchy loss weighs outliers down");
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setUseReciprocalCorrespondences(
    bool use) {
  reciprocal_ = use;
  if (use)
    warnIgnoredOnce(detail::kReciprocal,
                    "setUseReciprocalCorrespondences(true) is ignored: each surface point "
                    "matches its nearest in every keyframe");
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::addCorrespondenceRejector(
    const CorrespondenceRejectorPtr&) {
  warnIgnoredOnce(detail::kRejector, detail::kRejectorsRefused);
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setCorrespondenceEstimation(
    const CorrespondenceEstimationPtr&) {
  warnIgnoredOnce(detail::kCorrespondenceEstimation, detail::kCorrespondenceEstimationRefused);
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setTransformationEstimation(
    const TransformationEstimationPtr&) {
  warnIgnoredOnce(detail::kTransformationEstimation, detail::kTransformationEstimationRefused);
}

// What was set through a pcl::Registration pointer, which the refusing setters above do not see.
template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::warnIgnoredBaseSettings() const {
  if (!correspondence_rejectors_.empty())
    warnIgnoredOnce(detail::kRejector, detail::kRejectorsRefused);
  if (correspondence_estimation_)
    warnIgnoredOnce(detail::kCorrespondenceEstimation, detail::kCorrespondenceEstimationRefused);
  if (transformation_estimation_)
    warnIgnoredOnce(detail::kTransformationEstimation, detail::kTransformationEstimationRefused);
  if (ransac_iterations_ != 0 || inlier_threshold_ != 0.05)
    warnIgnoredOnce(detail::kRansac,
                    "the RANSAC settings are ignored: outliers are weighed down by the robust "
                    "loss, not rejected");
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::slideIfWeak(
    const PointCloudSource& source, const RegistrationParams& params) {
  slide_result_ = SlideResult();
  if (!slide_along_ || !isWeak(result_, params)) return;
  const SlideParams slide = slideParamsOf(params);
  std::vector<SlideTarget> targets;  // newest first: the newest decides what is informative
  const std::size_t n =
      std::min(keyframes_.size(), static_cast<std::size_t>(std::max(params.slide_keyframes, 1)));
  for (std::size_t age = 0; age < n; ++age) {
    Keyframe& kf = *keyframes_[keyframes_.size() - 1 - age];
    if (!kf.cloud) continue;
    if (!kf.slide_field) {
      kf.slide_field = std::make_unique<PointField>();
      kf.slide_field->build(detail::radarPointsOf(*kf.cloud), slide);
    }
    targets.push_back({kf.slide_field.get(), detail::planarOf(kf.pose)});
  }
  if (targets.empty()) return;
  slide_result_ =
      slideWeakRegistration(result_, detail::radarPointsOf(source), targets, slide, slide_scratch_);
}

template <typename PointSource, typename PointTarget>
template <typename PointT>
void PointToDistributionRegistration<PointSource, PointTarget>::extractFeatures(
    const pcl::PointCloud<PointT>& cloud, std::vector<SurfaceFeature>& features,
    std::vector<int>& point_of_feature) const {
  point_of_feature.clear();
  if constexpr (std::is_same_v<PointT, PointSurface>) {
    features.clear();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!detail::finitePoint(cloud[i])) continue;
      features.push_back(fromPointSurface(cloud[i]));
      point_of_feature.push_back(static_cast<int>(i));
    }
  } else {  // the grid estimation skips non-finite points itself
    GridNormalEstimation<PointT, PointSurface> estimator;
    estimator.setParams(feature_params_);
    // Non-owning pointer: the estimator only reads the cloud during compute().
    estimator.setInputCloud(
        typename pcl::PointCloud<PointT>::ConstPtr(&cloud, [](const pcl::PointCloud<PointT>*) {}));
    estimator.compute(features);
  }
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setInputTarget(
    const PointCloudTargetConstPtr& cloud) {
  keyframes_.clear();
  merged_target_.reset();
  single_target_ = true;
  keyframes_from_target_valid_ = false;  // features are computed at align(), with the settings then
  lazy_tree_->setCloudProvider({});
  if (cloud && !cloud->empty()) {
    Base::setInputTarget(cloud);
  } else {  // what the base class refuses (with a PCL_ERROR), and keeps its old cloud for
    target_ = cloud;
    target_cloud_updated_ = true;
  }
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::setInputSource(
    const PointCloudSourceConstPtr& cloud) {
  if (cloud && !cloud->empty()) {
    Base::setInputSource(cloud);
  } else {
    input_ = cloud;
    source_cloud_updated_ = true;
  }
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::clearKeyframes() {
  keyframes_.clear();
  single_target_ = false;
  keyframesChanged();
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::removeOldestKeyframe() {
  if (keyframes_.empty()) return;
  keyframes_.erase(keyframes_.begin());
  keyframesChanged();
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::addKeyframe(
    const PointCloudTargetConstPtr& cloud, const Eigen::Matrix4f& pose) {
  if (single_target_) {
    keyframes_.clear();
    single_target_ = false;
  }
  keyframes_.push_back(makeKeyframe(cloud, pose));
  keyframesChanged();
}

template <typename PointSource, typename PointTarget>
auto PointToDistributionRegistration<PointSource, PointTarget>::makeKeyframe(
    const PointCloudTargetConstPtr& cloud, const Eigen::Matrix4f& pose) const
    -> std::unique_ptr<Keyframe> {
  auto kf = std::make_unique<Keyframe>();
  kf->cloud = cloud;
  kf->pose = pose;
  if (cloud) extractFeatures(*cloud, kf->features, kf->point_of_feature);
  if (search_ == NeighbourSearch::kKdTree && !kf->features.empty())
    kf->index = std::make_unique<detail::KdTreeFeatureIndex>(kf->features);
  else
    kf->index = std::make_unique<HashGridFeatureIndex>(  // the odometry's cell: its fast path
        kf->features, keyframeGridCell_m(getRegistrationParams()));
  return kf;
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::keyframesChanged() {
  merged_target_.reset();
  static const PointCloudTargetConstPtr kEmpty(new PointCloudTarget);
  const PointCloudTargetConstPtr newest =
      keyframes_.empty() || !keyframes_.back()->cloud ? kEmpty : keyframes_.back()->cloud;
  target_ = newest;  // not through the base class, which prints an error for an empty one
  target_cloud_updated_ = true;
  lazy_tree_->setCloudProvider([this] { return mergedTarget(); });
}

template <typename PointSource, typename PointTarget>
typename PointToDistributionRegistration<PointSource, PointTarget>::PointCloudTarget::ConstPtr
PointToDistributionRegistration<PointSource, PointTarget>::mergedTarget() {
  if (single_target_) return target_;
  if (!merged_target_) {
    typename PointCloudTarget::Ptr merged(new PointCloudTarget);
    PointCloudTarget moved;
    for (const auto& kf : keyframes_) {
      if (!kf->cloud) continue;
      detail::transformCloud(*kf->cloud, moved, kf->pose);
      *merged += moved;
    }
    merged_target_ = merged;
  }
  return merged_target_;
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::align(PointCloudSource& output,
                                                                      const Matrix4& guess) {
  result_ = RegistrationResult();
  result_.reason = StopReason::kInvalidInput;  // stays so if the base class refuses the input
  result_.pose = detail::planarOf(guess);
  converged_ = false;
  final_transformation_ = guess;
  transformation_ = guess;
  Base::align(output, guess);
}

template <typename PointSource, typename PointTarget>
void PointToDistributionRegistration<PointSource, PointTarget>::computeTransformation(
    PointCloudSource& output, const Matrix4& guess) {
  converged_ = false;
  final_transformation_ = guess;
  transformation_ = guess;
  nr_iterations_ = 0;
  result_ = RegistrationResult();
  result_.pose = detail::planarOf(guess);
  warnIgnoredBaseSettings();
  // setIndices(): the base class copied the selected points into output; those are the source.
  PointCloudSourceConstPtr source = input_;
  if (input_ && indices_ && indices_->size() != input_->size())
    source = std::make_shared<const PointCloudSource>(output);
  auto finish = [&]() { detail::transformCloud(*source, output, final_transformation_); };
  // A target without a finite point: the single target, or all keyframes together.
  bool target_valid = false;
  if (single_target_) {
    target_valid = target_ && detail::anyFinite(*target_);
  } else {
    for (const auto& kf : keyframes_)
      target_valid = target_valid || (kf->cloud && detail::anyFinite(*kf->cloud));
  }
  // Bad input never throws out of align(): it is reported as the stop reason.
  if (!guess.allFinite() || !source || !detail::anyFinite(*source) || !target_valid) {
    result_.reason = StopReason::kInvalidInput;
    if (guess.allFinite() && source) finish();
    return;
  }
  if (single_target_ && !keyframes_from_target_valid_) {
    keyframes_.clear();
    keyframes_.push_back(makeKeyframe(target_, Eigen::Matrix4f::Identity()));
    keyframes_from_target_valid_ = true;
  }
  extractFeatures(*source, source_features_, source_point_of_feature_);
  std::vector<KeyframeView> views;
  std::vector<std::size_t> keyframe_of_view;
  for (std::size_t k = 0; k < keyframes_.size(); ++k)
    if (!keyframes_[k]->features.empty()) {
      views.push_back({&keyframes_[k]->features, detail::planarOf(keyframes_[k]->pose),
                       keyframes_[k]->index.get()});
      keyframe_of_view.push_back(k);
    }

  IterationCallback callback;
  if (update_visualizer_) {
    callback = [&](const Se2& x, const std::vector<Correspondence>& matches) {
      PointCloudSource moved;
      detail::transformCloud(*source, moved, x.matrix().cast<float>());
      pcl::Indices src, tgt;
      // Indices name points of the clouds only when the clouds are the features themselves.
      if constexpr (std::is_same_v<PointSource, PointSurface> &&
                    std::is_same_v<PointTarget, PointSurface>) {
        std::vector<std::size_t> offset(keyframes_.size(), 0);
        for (std::size_t k = 1; k < keyframes_.size(); ++k)
          offset[k] =
              offset[k - 1] + (keyframes_[k - 1]->cloud ? keyframes_[k - 1]->cloud->size() : 0);
        for (const auto& m : matches) {
          const Keyframe& kf = *keyframes_[keyframe_of_view[m.keyframe]];
          src.push_back(source_point_of_feature_[m.source]);
          tgt.push_back(static_cast<int>(offset[keyframe_of_view[m.keyframe]] +
                                         kf.point_of_feature[m.target]));
        }
      }
      update_visualizer_(moved, src, *mergedTarget(), tgt);
    };
  }
  if (source_features_.empty() || views.empty()) {
    result_.reason = StopReason::kTooFewCorrespondences;
    finish();
    return;
  }
  const RegistrationParams params = getRegistrationParams();
  result_ = registerToKeyframes(source_features_, views, detail::planarOf(guess), params, callback);
  slideIfWeak(*source, params);
  nr_iterations_ = result_.outer_iterations;
  converged_ = result_.converged;
  if (converged_) {
    // Replace the planar part of the guess; its z, roll and pitch stay.
    const double dyaw = result_.pose.yaw_rad - detail::planarOf(guess).yaw_rad;
    Matrix4 T = guess;
    T.template topLeftCorner<3, 3>() =
        Eigen::AngleAxisf(static_cast<float>(dyaw), Eigen::Vector3f::UnitZ()).toRotationMatrix() *
        guess.template topLeftCorner<3, 3>();
    T(0, 3) = static_cast<float>(result_.pose.x_m);
    T(1, 3) = static_cast<float>(result_.pose.y_m);
    final_transformation_ = T;
    transformation_ = T;
  }
  finish();
}

}  // namespace cfear
