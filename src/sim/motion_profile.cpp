#include "cfear/sim/motion_profile.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"

namespace cfear::sim {

MotionProfile::MotionProfile(std::vector<ProfileSample> samples) : samples_(std::move(samples)) {
  for (std::size_t i = 1; i < samples_.size(); ++i)
    if (!(samples_[i].t_s > samples_[i - 1].t_s))
      throw Error("", "motion profile times must increase");
}

Se2 MotionProfile::at(double t_s) const {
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
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m),
          a.yaw_rad + u * (b.yaw_rad - a.yaw_rad)};
}

double MotionProfile::length_m() const {
  double length = 0;
  for (std::size_t i = 1; i < samples_.size(); ++i)
    length +=
        std::hypot(samples_[i].x_m - samples_[i - 1].x_m, samples_[i].y_m - samples_[i - 1].y_m);
  return length;
}

MotionProfile generateDrive(const DriveParams& params) {
  if (!(params.length_m > 0)) throw Error("", "drive length must be positive");
  std::mt19937 rng(params.seed * 7919u + 17u);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  constexpr double kDt = 0.01;             // 100 Hz samples
  constexpr double kAccel = 2.0;           // m/s^2, a calm driver
  constexpr double kLateral = 2.5;         // m/s^2 lateral acceleration in turns
  constexpr double kCurvatureRate = 0.02;  // 1/m per metre: steering is turned gradually
  std::vector<ProfileSample> samples{{0.0, 0.0, 0.0, 0.0}};
  double t = 0, x = 0, y = 0, yaw = 0, v = 0, k = 0, travelled = 0;
  // One 10 ms step towards a target speed and curvature (curvature changes along the path
  // at a bounded rate, like a driver turning the wheel: clothoid entries and exits).
  auto step = [&](double target_v, double target_k) {
    v = std::max(0.0, v + std::clamp(target_v - v, -kAccel * kDt, kAccel * kDt));
    const double ds = v * kDt;
    k += std::clamp(target_k - k, -kCurvatureRate * ds, kCurvatureRate * ds);
    if (std::abs(k) > 1e-12) {  // exact arc integration over the step
      const double dyaw = k * ds;
      x += (std::sin(yaw + dyaw) - std::sin(yaw)) / k;
      y -= (std::cos(yaw + dyaw) - std::cos(yaw)) / k;
      yaw += dyaw;
    } else {
      x += ds * std::cos(yaw);
      y += ds * std::sin(yaw);
    }
    t += kDt;
    travelled += ds;
    samples.push_back({t, x, y, yaw});
    return ds;
  };
  while (travelled < params.length_m) {
    const double r = uni(rng);
    if (params.straight || r < 0.55 || (r >= 0.9 && !params.stops)) {  // a straight
      const double f = params.min_cruise_fraction;
      const double target_v = params.max_speed_mps * (f + (1 - f) * uni(rng));
      for (double done = 0, len = params.min_straight_m + params.straight_span_m * uni(rng);
           done < len && travelled < params.length_m;)
        done += step(target_v, 0);
    } else if (r < 0.9) {  // a turn: brake before it, then steer in, hold, steer out
      const double radius = params.min_turn_radius_m +
                            params.turn_radius_span_m * uni(rng) * uni(rng);  // more sharp ones
      const double angle = params.min_turn_angle_rad + uni(rng) * params.turn_angle_span_rad;
      const double sign = uni(rng) < 0.5 ? -1 : 1;
      const double turn_v = std::min(params.max_speed_mps, std::sqrt(kLateral * radius));
      while (v > turn_v + 1e-6 && travelled < params.length_m) step(turn_v, 0);
      const double yaw0 = yaw;
      // Hold the turn until the exit ramp will complete the planned heading change.
      while (std::abs(yaw - yaw0) < angle - k * k / (2 * kCurvatureRate) &&
             travelled < params.length_m)
        if (step(turn_v, sign / radius) == 0) break;
    } else {  // a stop of a few seconds
      const double hold_s = 2 + 6 * uni(rng);
      while (v > 1e-6 && travelled < params.length_m) step(0, 0);
      for (double held = 0; held < hold_s; held += kDt) step(0, 0);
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
  return profileFromPoses(chainOxfordRadarOdometry(rows, stamps, csv_path), scan_period_s);
}

MotionProfile profileFromPoses(const Trajectory& poses, double frame_period_s) {
  if (!(frame_period_s > 0) || !std::isfinite(frame_period_s))
    throw Error("", "the frame period of a motion profile must be a positive number of seconds");
  std::vector<ProfileSample> samples;
  double unwrapped = 0, previous = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Se2 p = Se2::fromMatrix(poses[k].pose);
    unwrapped += k == 0 ? p.yaw_rad : std::remainder(p.yaw_rad - previous, kTwoPi);
    previous = p.yaw_rad;
    samples.push_back({k * frame_period_s, p.x_m, p.y_m, unwrapped});
  }
  return MotionProfile(std::move(samples));
}

}  // namespace cfear::sim
