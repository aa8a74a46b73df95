#include "comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <future>

#include "cfear/eval/drift_metric.h"
#include "progress.h"

namespace cfear::cli {

void runLockstep(const ScanSequence& sequence, std::size_t scans,
                 const std::vector<Contender*>& contenders, const std::string& label, bool quiet) {
  for (Contender* p : contenders) {
    Contender& c = *p;
    c.odometry = c.pcl ? std::make_unique<RadarOdometry>(c.config, makePclMatcher(*c.pcl))
                       : std::make_unique<RadarOdometry>(c.config);
    c.ms_per_scan.clear();
    c.fallbacks = 0;
    c.error.clear();
  }
  Progress progress(scans, label, quiet);
  std::future<PolarScan> next = std::async(std::launch::async, [&] { return sequence.read(0); });
  for (std::size_t i = 0; i < scans; ++i) {
    const PolarScan scan = next.get();
    if (i + 1 < scans)
      next = std::async(std::launch::async, [&, i] { return sequence.read(i + 1); });
    for (Contender* p : contenders) {
      Contender& c = *p;
      if (!c.error.empty()) continue;
      try {
        const auto t0 = std::chrono::steady_clock::now();
        const ScanReport r = c.odometry->process(scan);
        c.ms_per_scan.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        c.fallbacks += r.fallback;
      } catch (const std::exception& e) {
        c.error = "stopped at scan " + std::to_string(i) + ": " + e.what();
      }
    }
    progress.update(i + 1);
  }
  progress.finish();
}

Accuracy accuracyOf(const Contender& c, const Trajectory& ground_truth) {
  Accuracy a;
  const Trajectory& est = c.odometry->trajectory();
  if (!c.error.empty() || est.size() < 2 || est.size() > ground_truth.size()) return a;
  const Trajectory gt(ground_truth.begin(),
                      ground_truth.begin() + static_cast<std::ptrdiff_t>(est.size()));
  for (std::size_t i = 1; i < est.size(); ++i) {
    const Eigen::Matrix4d e = rigidInverse(rigidInverse(gt[i - 1].pose) * gt[i].pose) *
                              (rigidInverse(est[i - 1].pose) * est[i].pose);
    const Se2 p = Se2::fromMatrix(e);
    a.gross_pairs += std::hypot(p.x_m, p.y_m) > kGrossPairError_m ||
                     std::abs(p.yaw_rad) * 180 / M_PI > kGrossPairError_deg;
  }
  const DriftResult drift = kittiDrift(gt, est);
  if (!drift.segments.empty()) {
    a.drift = true;
    a.translation = drift.translation_percent;
    a.rotation = drift.rotation_deg_per_100m;
  } else {
    const TrajectoryErrors e = trajectoryErrors(gt, est);
    a.translation = e.rpe_mean_m;
    a.rotation = e.rpe_mean_deg;
  }
  return a;
}

}  // namespace cfear::cli
