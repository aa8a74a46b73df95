#include "cfear/sim/motion_profile.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "cfear/error.h"
#include "cfear/ground_truth.h"

namespace cfear::sim {

MotionProfile::MotionProfile(std::vector<ProfileSample> samples) : samples_(std::move(samples)) {
  for (std::size_t i = 1; i < samples_.size(); ++i)
    if (!(samples_[i].t_s > samples_[i - 1].t_s))
      throw Error("", "motion profile times must increase");
}

Planar MotionProfile::at(double t_s) const {
  if (samples_.empty()) return {};
  if (t_s <= samples_.front().t_s) {
    const auto& s = samples_.front();
    return {s.x_m, s.y_m, s.yaw_rad};
  }
  if (t_s >= samples_.back().t_s) {
    const auto& s = samples_.back();
    return {s.x_m, s.y_m, s.yaw_rad};
  }
  const auto hi = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                                   [](double t, const ProfileSample& s) { return t < s.t_s; });
  const auto& b = *hi;
  const auto& a = *(hi - 1);
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m), a.yaw_rad + u * (b.yaw_rad - a.yaw_rad)};
}

double MotionProfile::length_m() const {
  double length = 0;
  for (std::size_t i = 1; i < samples_.size(); ++i)
    length += std::hypot(samples_[i].x_m - samples_[i - 1].x_m, samples_[i].y_m - samples_[i - 1].y_m);
  return length;
}

MotionProfile generateDrive(const DriveParams& params) {
  if (!(params.length_m > 0)) throw Error("", "drive length must be positive");
  std::mt19937 rng(params.seed * 7919u + 17u);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  constexpr double kDt = 0.01;        // 100 Hz samples
  constexpr double kAccel = 2.0;      // m/s^2, a calm driver
  constexpr double kLateral = 2.5;    // m/s^2 lateral acceleration limit in turns
  std::vector<ProfileSample> samples{{0.0, 0.0, 0.0, 0.0}};
  double t = 0, x = 0, y = 0, yaw = 0, v = 0, travelled = 0;
  // A plan of manoeuvres: each has a target speed, a length and a curvature.
  while (travelled < params.length_m) {
    const double r = uni(rng);
    double segment_m, curvature = 0, target_v;
    bool stop = false;
    if (params.straight || r < 0.55) {
      segment_m = 60 + 240 * uni(rng);
      target_v = params.max_speed_mps * (0.5 + 0.5 * uni(rng));
    } else if (r < 0.9) {
      const double radius = 8 + 52 * uni(rng) * uni(rng);  // more sharp turns than wide ones
      const double angle = (M_PI / 6 + uni(rng) * M_PI / 3) * (uni(rng) < 0.5 ? -1 : 1);
      segment_m = radius * std::abs(angle);
      curvature = (angle > 0 ? 1 : -1) / radius;
      target_v = std::min(params.max_speed_mps, std::sqrt(kLateral * radius));
    } else {
      segment_m = 0;
      target_v = 0;
      stop = true;
    }
    // Slow down before a turn (or a stop), then follow the segment.
    const double hold_s = stop ? 2 + 6 * uni(rng) : 0;
    double segment_done = 0, held = 0;
    while ((stop ? (v > 1e-6 || held < hold_s) : segment_done < segment_m) &&
           travelled < params.length_m) {
      const double dv = std::clamp(target_v - v, -kAccel * kDt, kAccel * kDt);
      v = std::max(0.0, v + dv);
      if (stop && v <= 1e-6) held += kDt;
      const double ds = v * kDt;
      const double k = curvature;
      // Exact arc integration over the step.
      if (std::abs(k) > 1e-12) {
        const double dyaw = k * ds;
        x += (std::sin(yaw + dyaw) - std::sin(yaw)) / k;
        y -= (std::cos(yaw + dyaw) - std::cos(yaw)) / k;
        yaw += dyaw;
      } else {
        x += ds * std::cos(yaw);
        y += ds * std::sin(yaw);
      }
      t += kDt;
      segment_done += ds;
      travelled += ds;
      samples.push_back({t, x, y, yaw});
    }
  }
  return MotionProfile(std::move(samples));
}

MotionProfile profileFromOxfordOdometry(const std::string& csv_path, double scan_period_s,
                                        std::size_t max_scans) {
  const auto rows = readOxfordRadarOdometry(csv_path);
  if (rows.empty()) throw Error(csv_path, "no motion rows in trajectory file");
  // Scans in order: each row's destination, then the last row's source.
  std::vector<std::int64_t> stamps;
  for (const auto& r : rows) stamps.push_back(r.destination_radar_timestamp_us);
  stamps.push_back(rows.back().source_radar_timestamp_us);
  for (std::size_t i = 1; i < stamps.size(); ++i)
    if (stamps[i] <= stamps[i - 1])
      throw Error(csv_path, "radar timestamps do not increase at row " + std::to_string(i + 1));
  if (max_scans > 0 && stamps.size() > max_scans) stamps.resize(max_scans);
  const Trajectory poses = chainOxfordRadarOdometry(rows, stamps, csv_path);
  std::vector<ProfileSample> samples;
  double unwrapped = 0, previous = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Planar p = toPlanar(poses[k].pose);
    unwrapped += k == 0 ? p.yaw_rad : std::remainder(p.yaw_rad - previous, 2 * M_PI);
    previous = p.yaw_rad;
    samples.push_back({k * scan_period_s, p.x_m, p.y_m, unwrapped});
  }
  return MotionProfile(std::move(samples));
}

}  // namespace cfear::sim
