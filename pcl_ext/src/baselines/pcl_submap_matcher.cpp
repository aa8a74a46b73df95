// A pcl::Registration as the odometry's ScanMatcher: the keyframe FIFO, the target built
// from it in the newest keyframe's frame, and the scan converted to pcl::PointXYZ.
#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>

#include <cmath>
#include <cstdio>
#include <deque>

#include "cfear/enum_names.h"
#include "cfear/error.h"
#include "pcl_registrations.h"

namespace cfear {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

class PclSubmapMatcher : public ScanMatcher {
 public:
  explicit PclSubmapMatcher(const PclMatcherParams& params)
      : params_(params),
        registration_(makeRegistration()),
        per_scan_(params.method == PclMethod::kNdt2d) {}

  std::string name() const override { return pclMethodName(params_.method); }
  bool usesSurfacePoints() const override { return params_.input == PclInput::kSurfacePoints; }

  std::size_t keyframeCount() const override { return keyframes_.size(); }

  MatchResult match(const MatcherScan& scan, const Se2& guess) override {
    MatchResult out;
    out.pose = guess;
    if (keyframes_.empty()) {
      out.reason = StopReason::kInvalidInput;
      return out;
    }
    // NDT-2D works in the guess's frame with a fresh object for every scan (it rebuilds its
    // grid on every call anyway), because of two properties of PCL 1.13's ndt_2d.hpp: its
    // Jacobian treats the transformed point as the untransformed one, exact only while the
    // current estimate is the identity, and an identity guess leaves the previous call's
    // result in place as the starting point.
    const Eigen::Matrix4d anchor =
        per_scan_ ? guess.matrix() : keyframes_.back().pose;  // T_world_target
    if (per_scan_) {
      registration_ = makeRegistration();
      target_stale_ = true;
    }
    if (target_stale_) rebuildTarget(anchor);
    const Cloud::ConstPtr source = convert(scan);
    out.correspondences = static_cast<int>(source->size());
    if (source->size() < 10 || target_->size() < 10) {
      out.reason = StopReason::kTooFewCorrespondences;
      return out;
    }
    const Eigen::Matrix4f guess_in_anchor = (rigidInverse(anchor) * guess.matrix()).cast<float>();
    registration_->setInputSource(source);
    Cloud aligned;
    registration_->align(aligned, guess_in_anchor);
    const Eigen::Matrix4f result = registration_->getFinalTransformation();
    if (!registration_->hasConverged() || !result.allFinite()) {
      out.reason = StopReason::kIterationLimit;
      return out;
    }
    out.converged = true;
    out.reason = StopReason::kConverged;
    out.pose = Se2::fromMatrix(anchor * result.cast<double>());
    return out;
  }

 protected:
  void storeKeyframe(const MatcherScan& scan, const Se2& pose) override {
    keyframes_.push_back({convert(scan), pose.matrix()});
    target_stale_ = true;
  }
  void dropOldestKeyframe() override {
    if (keyframes_.empty()) return;
    keyframes_.pop_front();
    target_stale_ = true;
  }

 private:
  struct Keyframe {
    Cloud::ConstPtr cloud;  // in the keyframe's own frame
    Eigen::Matrix4d pose;   // T_world_keyframe
  };

  // The scan as PCL points; the last conversion is kept, since a scan that becomes a
  // keyframe is converted twice (match, then addKeyframe). Scans are told apart by timestamp.
  Cloud::ConstPtr convert(const MatcherScan& scan) {
    if (last_cloud_ && scan.timestamp_us == last_timestamp_us_) return last_cloud_;
    Cloud::Ptr cloud(new Cloud);
    if (usesSurfacePoints()) {
      for (const auto& f : scan.features)
        cloud->push_back(
            pcl::PointXYZ(static_cast<float>(f.mean.x()), static_cast<float>(f.mean.y()), 0.0f));
    } else {
      cloud->reserve(scan.points.size());
      for (const auto& p : scan.points) cloud->push_back(pcl::PointXYZ(p.x_m, p.y_m, 0.0f));
      if (params_.voxel_leaf_m > 0) {
        pcl::VoxelGrid<pcl::PointXYZ> grid;
        const float leaf = static_cast<float>(params_.voxel_leaf_m);
        grid.setLeafSize(leaf, leaf, leaf);
        grid.setInputCloud(cloud);
        Cloud::Ptr reduced(new Cloud);
        grid.filter(*reduced);
        cloud = reduced;
      }
    }
    last_timestamp_us_ = scan.timestamp_us;
    last_cloud_ = cloud;
    return cloud;
  }

  baselines::Registration::Ptr makeRegistration() const {
    switch (params_.method) {
      case PclMethod::kIcp:
        return baselines::makeIcp(params_);
      case PclMethod::kGicp:
        return baselines::makeGicp(params_);
      case PclMethod::kNdt:
        return baselines::makeNdt(params_);
      case PclMethod::kNdt2d:
        return baselines::makeNdt2d(params_);
    }
    return nullptr;
  }

  // The union of the keyframes in the frame `anchor` (T_world_anchor): the newest keyframe,
  // so that float stays precise far from the start and the target changes only with them.
  void rebuildTarget(const Eigen::Matrix4d& anchor) {
    Cloud::Ptr target(new Cloud);
    const Eigen::Matrix4d anchor_inverse = rigidInverse(anchor);
    for (const Keyframe& k : keyframes_) {
      Cloud moved;
      pcl::transformPointCloud(*k.cloud, moved,
                               Eigen::Matrix4f((anchor_inverse * k.pose).cast<float>()));
      *target += moved;
    }
    target_ = target;
    registration_->setInputTarget(target_);
    target_stale_ = false;
  }

  PclMatcherParams params_;
  baselines::Registration::Ptr registration_;
  bool per_scan_;  // a fresh registration and target, in the guess's frame, for every scan
  std::deque<Keyframe> keyframes_;
  Cloud::ConstPtr target_;
  bool target_stale_ = true;
  std::int64_t last_timestamp_us_ = 0;
  Cloud::ConstPtr last_cloud_;
};

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g m", v);
  return text;
}

}  // namespace

namespace {
constexpr EnumNames<PclMethod, 4> kPclMethodNames{{{PclMethod::kIcp, "pcl-icp"},
                                                   {PclMethod::kGicp, "pcl-gicp"},
                                                   {PclMethod::kNdt, "pcl-ndt"},
                                                   {PclMethod::kNdt2d, "pcl-ndt2d"}}};
}  // namespace

std::string pclMethodName(PclMethod method) { return nameOf(method, kPclMethodNames); }

std::optional<PclMethod> pclMethodFromName(const std::string& name) {
  return valueNamed(name, kPclMethodNames);
}

PclMatcherParams pclSetting(PclMethod method, PclInput input, double value,
                            double ndt2d_step_size) {
  PclMatcherParams p;
  p.method = method;
  p.input = input;
  p.voxel_leaf_m = input == PclInput::kFilteredPoints ? 0.5 : 0.0;
  p.max_correspondence_m = value;
  p.cell_m = value;
  p.ndt2d_step_size = ndt2d_step_size;
  return p;
}

std::string pclSettingText(const PclMatcherParams& p) {
  std::string input = p.input == PclInput::kSurfacePoints ? "surface points" : "filtered points";
  if (p.input == PclInput::kFilteredPoints && p.voxel_leaf_m > 0)
    input += " (voxel " + metres(p.voxel_leaf_m) + ")";
  const bool icp_like = p.method == PclMethod::kIcp || p.method == PclMethod::kGicp;
  std::string text = input + (icp_like ? ", d_max " + metres(p.max_correspondence_m)
                                       : ", cell " + metres(p.cell_m));
  if (p.method == PclMethod::kNdt2d) {
    char step[32];
    std::snprintf(step, sizeof step, ", step %g", p.ndt2d_step_size);
    text += step;
  }
  return text;
}

std::unique_ptr<ScanMatcher> makePclMatcher(const PclMatcherParams& params) {
  if (!(params.max_correspondence_m > 0) || !(params.cell_m > 0) || params.max_iterations < 1 ||
      !(params.voxel_leaf_m >= 0) || !(params.ndt2d_step_size > 0) ||
      !(params.grid_half_extent_m > params.cell_m))
    throw Error("", "invalid PCL matcher settings: " + pclSettingText(params));
  return std::make_unique<PclSubmapMatcher>(params);
}

std::vector<PclMatcherParams> pclSweep(PclMethod method) {
  std::vector<PclMatcherParams> sweep;
  auto add = [&](PclInput input, double value, double step) {
    sweep.push_back(pclSetting(method, input, value, step));
  };
  switch (method) {
    case PclMethod::kIcp:
    case PclMethod::kGicp:
      for (const PclInput input : {PclInput::kSurfacePoints, PclInput::kFilteredPoints})
        for (const double d : {1.0, 2.0, 4.0}) add(input, d, 1);
      break;
    case PclMethod::kNdt:
      for (const double cell : {2.0, 4.0, 8.0}) add(PclInput::kFilteredPoints, cell, 1);
      break;
    case PclMethod::kNdt2d:
      for (const double cell : {2.0, 4.0, 8.0})
        for (const double step : {1.0, 0.1, 0.03}) add(PclInput::kFilteredPoints, cell, step);
      break;
  }
  return sweep;
}

}  // namespace cfear
