#include "cfear/synthetic_sequence.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "cfear/atomic_file.h"
#include "cfear/dataset_constants.h"
#include "cfear/error.h"
#include "cfear/navtech_png.h"
#include "cfear/pose.h"

namespace cfear {

namespace {

struct Segment {
  Eigen::Vector2d a, b;
  double reflectivity;  // peak intensity of a head-on return
};

// Unicycle motion: constant speed and yaw rate, starting at the origin facing +x.
Planar vehiclePose(const SyntheticSequenceParams& p, double t_s) {
  const double yaw = p.yaw_rate_radps * t_s;
  if (std::abs(p.yaw_rate_radps) < 1e-9) return {p.speed_mps * t_s, 0.0, 0.0};
  const double r = p.speed_mps / p.yaw_rate_radps;
  return {r * std::sin(yaw), r * (1.0 - std::cos(yaw)), yaw};
}

// Ray-segment intersection distance, or infinity.
double rayHit(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = dir.x() * e.y() - dir.y() * e.x();
  if (std::abs(denom) < 1e-12) return INFINITY;
  const Eigen::Vector2d w = s.a - origin;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
  return (t > 0 && u >= 0 && u <= 1) ? t : INFINITY;
}

std::vector<Segment> makeStreet(std::mt19937& rng, double length_m) {
  std::vector<Segment> world;
  std::uniform_real_distribution<double> gap(2.0, 8.0), facade(6.0, 25.0), refl(90.0, 140.0),
      side(9.0, 16.0), pole(0.0, 1.0);
  for (double sign : {-1.0, 1.0}) {
    double x = -60.0;
    while (x < length_m) {  // building facades with gaps between them
      const double len = facade(rng), y = sign * side(rng);
      world.push_back({{x, y}, {x + len, y + 0.5 * sign * pole(rng)}, refl(rng)});
      x += len + gap(rng);
    }
  }
  for (double x = -50.0; x < length_m; x += 7.0 + 10.0 * pole(rng)) {  // poles as short segments
    const double y = (pole(rng) < 0.5 ? -1 : 1) * (5.0 + 3.0 * pole(rng));
    world.push_back({{x - 0.15, y}, {x + 0.15, y}, refl(rng) + 20.0});
  }
  return world;
}

}  // namespace

void writeSyntheticOxfordSequence(const std::string& folder, const SyntheticSequenceParams& params) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(folder + "/radar", ec);
  fs::create_directories(folder + "/gt", ec);
  if (ec) throw Error(folder, "cannot create folder (" + ec.message() + ")");
  std::mt19937 rng(params.seed);
  const double sweep_s = kNominalSweep_s;
  const std::vector<Segment> world =
      makeStreet(rng, params.speed_mps * sweep_s * (params.num_scans + 4) + 100.0);
  std::uniform_int_distribution<int> noise(0, 45);  // noise floor stays below z_min = 60
  std::normal_distribution<double> speckle(1.0, 0.1);
  const std::int64_t t_start_us = 1600000000000000LL;
  const int n_az = 400;
  const double azimuth_period_us = sweep_s * 1e6 / n_az;

  std::vector<std::int64_t> names, mids;
  for (int s = 0; s < params.num_scans; ++s) {
    PolarScan scan;
    scan.num_azimuths = n_az;
    scan.num_bins = kOxfordBins;
    scan.range_resolution_m = kOxfordResolution_m;
    scan.intensity.resize(static_cast<std::size_t>(n_az) * kOxfordBins);
    scan.valid.assign(n_az, 1);
    for (auto& v : scan.intensity) v = static_cast<std::uint8_t>(noise(rng));
    for (int a = 0; a < n_az; ++a) {
      const std::int64_t t_us =
          t_start_us + std::llround((s * n_az + a) * azimuth_period_us);
      scan.azimuth_time_us.push_back(t_us);
      // Oxford's encoder pattern: 13, 27, ... 5599 (14 counts per azimuth).
      const double theta = 2.0 * M_PI * (13 + 14 * a) / kNavtechEncoderCountsPerTurn;
      scan.azimuth_rad.push_back(theta);
      const Planar pose = vehiclePose(params, 1e-6 * (t_us - t_start_us));
      const Eigen::Vector2d origin(pose.x_m, pose.y_m);
      const Eigen::Vector2d dir(std::cos(pose.yaw_rad + theta), std::sin(pose.yaw_rad + theta));
      double best = INFINITY, refl = 0;
      for (const auto& seg : world) {
        const double r = rayHit(origin, dir, seg);
        if (r < best) best = r, refl = seg.reflectivity;
      }
      const double bin = best / kOxfordResolution_m - 0.5;
      if (!std::isfinite(best) || bin >= kOxfordBins - 3) continue;
      // A return spreads over a few bins; attenuation with range, speckle on the peak.
      const double peak = refl * speckle(rng) * std::max(0.5, 1.0 - best / 400.0);
      const int b0 = static_cast<int>(std::lround(bin));
      const double profile[] = {0.55, 1.0, 0.7, 0.35};
      for (int k = 0; k < 4; ++k) {
        const int b = b0 - 1 + k;
        if (b < 0) continue;
        const double v = std::min(255.0, peak * profile[k]);
        std::uint8_t& cell = scan.row(a)[b];
        cell = std::max<std::uint8_t>(cell, static_cast<std::uint8_t>(v));
      }
    }
    scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
    names.push_back(scan.azimuth_time_us.front());
    mids.push_back(scan.timestamp_us);
    encodeNavtechPng(scan, folder + "/radar/" + std::to_string(names.back()) + ".png");
  }
  writeTextFileAtomically(folder + "/radar.timestamps", [&](std::ostream& out) {
    for (auto n : names) out << n << " 1\n";
  });
  writeTextFileAtomically(folder + "/gt/radar_odometry.csv", [&](std::ostream& out) {
    out << "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
           "destination_radar_timestamp\n";
    out.precision(10);
    for (int s = 1; s < params.num_scans; ++s) {
      const Planar p0 = vehiclePose(params, 1e-6 * (mids[s - 1] - t_start_us));
      const Planar p1 = vehiclePose(params, 1e-6 * (mids[s] - t_start_us));
      const Planar rel = toPlanar(rigidInverse(planarPose(p0.x_m, p0.y_m, p0.yaw_rad)) *
                                  planarPose(p1.x_m, p1.y_m, p1.yaw_rad));
      out << mids[s] << ',' << mids[s - 1] << ',' << rel.x_m << ',' << rel.y_m << ",0,0,0,"
          << rel.yaw_rad << ',' << names[s] << ',' << names[s - 1] << '\n';
    }
  });
}

}  // namespace cfear
