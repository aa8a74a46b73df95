#include "cfear/sim/radar_simulator.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "cfear/angles.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/sim/path_index.h"

namespace cfear::sim {

namespace {

// xorshift64*: a fast, deterministic generator for the 1.5 million noise bins of a scan.
struct FastRng {
  std::uint64_t s;
  explicit FastRng(std::uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL) {}
  std::uint64_t next() {
    s ^= s >> 12;
    s ^= s << 25;
    s ^= s >> 27;
    return s * 0x2545F4914F6CDD1DULL;
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }
  double normal() {  // Box-Muller; returns are few, so speed does not matter here
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(kTwoPi * u2);
  }
};

struct Return {
  int bin;
  double power;  // linear
};

double toPower(double units) { return std::pow(10.0, units / 20.0); }  // 1 unit ~ 0.5 dB
double toUnits(double power) { return 20.0 * std::log10(power); }

}  // namespace

RadarSimulator::RadarSimulator(const World& world, const MotionProfile& profile,
                               const SensorPreset& sensor, const RadarModel& model,
                               std::uint32_t seed)
    : world_(world), profile_(profile), sensor_(sensor), model_(model), seed_(seed) {
  // The noise floor of a log-detector radar: after the sensor's own background subtraction
  // a third of the bins read 0, the rest follow a long-tailed (exponential) law whose mean
  // falls with range as thermal and clutter noise drop.
  std::mt19937 rng(seed * 31u + 7u);
  std::exponential_distribution<double> exp1(1.0);
  exp_table_.resize(1 << 16);
  for (auto& v : exp_table_) v = static_cast<std::uint16_t>(std::min(65535.0, 256.0 * exp1(rng)));
  path_ = std::make_shared<PathIndex>(profile);
  path_length_m_ = path_->length_m();
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < model.moving_vehicles; ++i)
    vehicles_.push_back({-3.2, path_length_m_ * uni(rng), -(6 + 8 * uni(rng))});  // oncoming lane
  if (model.scene_traffic)
    vehicles_.insert(vehicles_.end(), world.traffic().begin(), world.traffic().end());
}

std::int64_t RadarSimulator::scanTimestamp_us(std::size_t k) const {
  return sensor_.start_time_us + static_cast<std::int64_t>(std::llround(k * model_.sweep_s * 1e6));
}

std::int64_t RadarSimulator::azimuthTime_us(std::size_t k, int azimuth) const {
  const double period_us = model_.sweep_s * 1e6 / model_.num_azimuths;
  const std::int64_t first_to_last = std::llround((model_.num_azimuths - 1) * period_us);
  // The first azimuth is placed so that midSweepTimestamp() of the scan is its timestamp.
  const std::int64_t first = scanTimestamp_us(k) - (first_to_last + 1) / 2;
  return first + std::llround(azimuth * period_us);
}

RadarSimulator::VehicleBox RadarSimulator::vehicleAt(const MovingVehicle& v,
                                                     std::int64_t t_us) const {
  const double t_s = 1e-6 * static_cast<double>(t_us - sensor_.start_time_us);
  // Vehicles drive along the ego path at their own speed, around it when they reach its end.
  double s = std::fmod(v.start_s + v.speed_mps * t_s, path_length_m_);
  if (s < 0) s += path_length_m_;
  const Se2 p = path_->at(s);
  const Eigen::Vector2d tan(std::cos(p.yaw_rad), std::sin(p.yaw_rad)), nor(-tan.y(), tan.x());
  return {Eigen::Vector2d(p.x_m, p.y_m) + v.lateral_offset_m * nor, 0.5 * v.length_m * tan,
          0.5 * v.width_m * nor};
}

bool RadarSimulator::onVehicle(const Eigen::Vector2d& world_m, std::int64_t t_us,
                               double margin_m) const {
  for (const auto& v : vehicles_) {
    const VehicleBox box = vehicleAt(v, t_us);
    const Eigen::Vector2d d = world_m - box.centre;
    const double along = std::abs(d.dot(box.half_length.normalized()));
    const double across = std::abs(d.dot(box.half_width.normalized()));
    if (along <= box.half_length.norm() + margin_m && across <= box.half_width.norm() + margin_m)
      return true;
  }
  return false;
}

Se2 RadarSimulator::poseAt(std::int64_t t_us) const {
  return profile_.at(1e-6 * static_cast<double>(t_us - sensor_.start_time_us));
}

PolarScan RadarSimulator::render(std::size_t k) const {
  const int n_az = model_.num_azimuths, n_bins = sensor_.num_bins;
  const double res = sensor_.resolution_m;
  PolarScan scan;
  scan.num_azimuths = n_az;
  scan.num_bins = n_bins;
  scan.range_resolution_m = res;
  scan.range_offset_m = sensor_.range_offset_m;
  scan.spin = sensor_.spin;
  scan.sensor = sensor_.model;
  scan.intensity.resize(static_cast<std::size_t>(n_az) * n_bins);
  scan.valid.assign(n_az, 1);
  FastRng rng(static_cast<std::uint64_t>(seed_) * 1000003ULL + k);
  const double max_range = res * n_bins + sensor_.range_offset_m;
  const PathIndex* path =
      vehicles_.empty() ? nullptr : path_.get();  // vehicles move along the road

  // Per-bin noise mean: falls linearly from near to far over the first 100 m.
  std::vector<std::uint32_t> noise_scale(n_bins);
  for (int b = 0; b < n_bins; ++b) {
    const double r = res * (b + 0.5);
    const double mean = model_.noise_mean_near +
                        (model_.noise_mean_far - model_.noise_mean_near) * std::min(1.0, r / 100.0);
    noise_scale[b] = static_cast<std::uint32_t>(mean * 256.0);  // 8.8 fixed point
  }
  const auto zero_threshold = static_cast<std::uint32_t>(model_.noise_zero_fraction * 65536.0);

  std::vector<std::vector<Return>> returns(n_az);
  std::vector<RayHit> hits;
  std::vector<Reflector> dynamic;
  // Sub-rays across a Gaussian beam; the gain (in intensity units) falls off the axis.
  const double sigma_deg = model_.beam_width_deg / 2.3548;
  for (int a = 0; a < n_az; ++a) {
    const std::int64_t t_us = azimuthTime_us(k, a);
    scan.azimuth_time_us.push_back(t_us);
    const int encoder = (sensor_.first_encoder + 14 * a) % kNavtechEncoderCountsPerTurn;
    const double theta = sensor_.format == DatasetKind::kMulran
                             ? kTwoPi * (a + 1) / n_az  // what the MulRan reader assumes
                             : kTwoPi * encoder / kNavtechEncoderCountsPerTurn;
    scan.azimuth_rad.push_back(theta);
    const Se2 pose = poseAt(t_us);  // the sensor moves during the sweep
    const Eigen::Vector2d origin(pose.x_m, pose.y_m);
    dynamic.clear();
    if (path) {
      for (const auto& v : vehicles_) {
        const VehicleBox box = vehicleAt(v, t_us);
        // A motorway's traffic is mostly out of range; the rays need test only what is in.
        if ((box.centre - origin).norm() > max_range + v.length_m) continue;
        const Eigen::Vector2d l = box.half_length, w = box.half_width;
        const Eigen::Vector2d c = box.centre;
        const Eigen::Vector2d q[4] = {c - l - w, c + l - w, c + l + w, c - l + w};
        for (int i = 0; i < 4; ++i)
          dynamic.push_back(
              {Reflector::Shape::kSegment, MaterialId::kCar, q[i], q[(i + 1) % 4], 0});
      }
    }
    for (int j = 0; j < model_.rays_per_beam; ++j) {
      const double offset_deg = model_.beam_width_deg * ((j + 0.5) / model_.rays_per_beam - 0.5);
      const double gain = -10.0 * offset_deg * offset_deg / (2 * sigma_deg * sigma_deg);  // units
      const double phi = pose.yaw_rad + theta + radiansFromDegrees(offset_deg);
      world_.castRay(origin, {std::cos(phi), std::sin(phi)}, max_range, dynamic, hits);
      double through_loss = 0;  // energy lost in vegetation in front of a hit
      for (const auto& h : hits) {
        const Material& m = material(h.material);
        // Radar equation in log units: spreading loss with range, a rougher surface returns
        // more at oblique incidence than a specular one, speckle from the many scatterers
        // within a resolution cell.
        const double incidence =
            (4 + 10 * m.specular) * std::log10(std::max(h.cos_incidence, 0.03));
        const double units =
            m.peak_intensity + gain - through_loss + incidence -
            model_.range_loss_per_decade * std::log10(std::max(h.range_m, 2.0) / 10.0) +
            model_.speckle_sigma * rng.normal();
        through_loss += 12.0 * (1.0 - m.penetration);  // what passes through is weakened
        const double bin_f = (h.range_m - sensor_.range_offset_m) / res - 0.5;
        const int b0 = static_cast<int>(std::lround(bin_f));
        // The range response of the FMCW chirp: a main lobe over a few bins, a longer tail
        // behind the target.
        static const double kSpread[] = {-18, -10, -4, 0,   -1,  -2,  -3.5,
                                         -5,  -7,  -9, -11, -13, -16, -19};
        const double p0 = toPower(units) / model_.rays_per_beam;
        for (int d = 0; d < 14; ++d) {
          const int b = b0 - 3 + d;
          if (b >= 0 && b < n_bins) returns[a].push_back({b, p0 * toPower(kSpread[d])});
        }
        // Multipath: energy bounced between the target and the vehicle (or a wall) comes
        // back later, as a ghost at about twice the range.
        if (units > 112 && rng.uniform() < model_.ghost_probability / model_.rays_per_beam) {
          const int bg = static_cast<int>(std::lround(2 * bin_f));
          for (int d = 0; d < 3; ++d)
            if (bg + d < n_bins) returns[a].push_back({bg + d, toPower(units - 34 - 4 * d)});
        }
      }
    }
  }

  // Combine contributions per bin (power adds), then the noise floor, sidelobes, leakage.
  std::vector<double> row_power;
  std::vector<std::pair<int, double>> strong;  // (bin, units) of strong returns per azimuth
  std::vector<std::vector<std::pair<int, double>>> strong_by_az(n_az);
  for (int a = 0; a < n_az; ++a) {
    auto& r = returns[a];
    std::sort(r.begin(), r.end(), [](const Return& x, const Return& y) { return x.bin < y.bin; });
    std::uint8_t* row = scan.row(a);
    // Noise floor first. Speckle in a real scan is correlated over several range bins
    // (the FFT window of the chirp spreads every scatterer), so the floor is drawn in runs
    // of 2-9 bins that share one level, with a little per-bin jitter.
    for (int b = 0; b < n_bins;) {
      const std::uint64_t x = rng.next();
      const int run = 2 + static_cast<int>((x >> 40) & 7);
      const bool zero = static_cast<std::uint32_t>(x & 0xffff) < zero_threshold;
      const std::uint32_t e = exp_table_[(x >> 16) & 0xffff];
      const int end = std::min(n_bins, b + run);
      for (; b < end; ++b) {
        if (zero) {
          row[b] = 0;
          continue;
        }
        const int jitter = static_cast<int>((x >> (48 + (b & 7))) & 3) - 1;
        const int v = 1 + static_cast<int>((e * noise_scale[b]) >> 16) + jitter;
        row[b] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
    }
    // Near-range leakage from transmitter to receiver: bright, decaying bins within 2 m.
    for (int b = 0; b < n_bins && res * b < 2.0; ++b) {
      const double v = 62 - 28 * (res * b / 2.0) + 6 * rng.normal();
      row[b] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
    for (std::size_t i = 0; i < r.size();) {
      const int bin = r[i].bin;
      double p = 0;
      for (; i < r.size() && r[i].bin == bin; ++i) p += r[i].power;
      const double units = std::min(255.0, toUnits(p));  // receiver saturation at 255
      if (units > row[bin]) row[bin] = static_cast<std::uint8_t>(std::max(0.0, units));
      if (units > 108) strong_by_az[a].push_back({bin, units});
    }
  }
  // Azimuth sidelobes: a strong reflector leaks into the neighbouring azimuths through the
  // antenna's sidelobes, weaker with angular distance.
  for (int a = 0; a < n_az; ++a)
    for (const auto& [bin, units] : strong_by_az[a])
      for (int d = 2; d <= 8; ++d)
        for (int sgn : {-1, 1}) {
          const int a2 = ((a + sgn * d) % n_az + n_az) % n_az;
          const double v = units - model_.sidelobe_level - 1.5 * d + 3 * rng.normal();
          std::uint8_t& cell = scan.row(a2)[bin];
          if (v > cell) cell = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
        }
  scan.timestamp_us = midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

}  // namespace cfear::sim
