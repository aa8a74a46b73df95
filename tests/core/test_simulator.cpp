// The simulator: deterministic, read back exactly by the dataset readers in every layout,
// close to the real Oxford scans, and faithful to a real motion profile.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/features/k_strongest.h"
#include "cfear/sim/sensor_preset.h"
#include "cfear/sim/sequence_writer.h"
#include "cfear/sim/simulated_sequence.h"
#include "test_data.h"

namespace {

using cfear::sim::SimulatedSequence;
using cfear::sim::SimulationParams;
using cfear::test::dataPath;

const char* kOxfordProfile = "oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv";

SimulationParams shortDrive(const std::string& sensor, std::size_t scans) {
  SimulationParams p;
  p.sensor = sensor;
  p.length_m = 200;
  p.max_scans = scans;
  p.seed = 3;
  return p;
}

double yawChange(const cfear::Trajectory& t) {
  double sum = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    sum += std::abs(cfear::Se2::fromMatrix(cfear::rigidInverse(t[i - 1].pose) * t[i].pose).yaw_rad);
  return sum;
}

TEST(Simulator, DeterministicForASeed) {
  const SimulatedSequence a(shortDrive("oxford", 30)), b(shortDrive("oxford", 30));
  auto other = shortDrive("oxford", 30);
  other.seed = 4;
  const SimulatedSequence c(other);
  const auto sa = a.read(25), sb = b.read(25), sc = c.read(25);
  EXPECT_EQ(sa.intensity, sb.intensity);
  EXPECT_EQ(sa.azimuth_time_us, sb.azimuth_time_us);
  EXPECT_NE(sa.intensity, sc.intensity);
}

// Written in each dataset layout and read back by the foundation's readers: identical
// intensities, timestamps, angles and names, ground truth to print precision.
class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, ReadersReturnWhatWasSimulated) {
  const SimulatedSequence sim(shortDrive(GetParam(), 8));
  cfear::test::TempFolder dir("sim_" + GetParam());
  cfear::sim::writeSimulatedSequence(sim, dir.str());
  const auto seq = cfear::openScanSequence(dir.str());
  const auto& sensor = cfear::sim::sensorPreset(GetParam());
  EXPECT_EQ(seq->kind(), sensor.format);
  ASSERT_EQ(seq->size(), sim.size());
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const auto want = sim.read(i);
    const auto got = seq->read(i);
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.num_bins, sensor.num_bins);
    EXPECT_EQ(got.intensity, want.intensity) << "scan " << i;
    EXPECT_EQ(got.azimuth_time_us, want.azimuth_time_us) << "scan " << i;
    EXPECT_EQ(got.azimuth_rad, want.azimuth_rad) << "scan " << i;
    EXPECT_EQ(got.timestamp_us, want.timestamp_us);
    EXPECT_EQ(got.range_resolution_m, sensor.resolution_m);
    EXPECT_EQ(got.sensor, sensor.model);
  }
  ASSERT_TRUE(seq->groundTruth().has_value());
  const auto& gt = *seq->groundTruth();
  ASSERT_EQ(gt.size(), sim.size());
  // Boreas stamps its poses at the file stamp (azimuth 199), the others at mid-sweep.
  cfear::Trajectory expected;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const std::int64_t t = sensor.format == cfear::DatasetKind::kBoreas
                               ? seq->entry(i).name_stamp_us
                               : sim.read(i).timestamp_us;
    const auto p = sim.simulator().poseAt(t);
    expected.push_back({t, cfear::Se2{p.x_m, p.y_m, p.yaw_rad}.matrix()});
  }
  expected = cfear::relativeToFirst(expected);
  for (std::size_t i = 0; i < gt.size(); ++i) {
    EXPECT_EQ(gt[i].timestamp_us, expected[i].timestamp_us);
    EXPECT_LT((gt[i].pose - expected[i].pose).cwiseAbs().maxCoeff(), 1e-6) << "pose " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(EverySensor, RoundTrip,
                         ::testing::Values("oxford", "boreas", "boreas-rt", "mulran"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// Side by side with the 11 real Oxford scans: the k-strongest filter keeps as many points,
// of the same intensities, from a simulated Oxford urban scan.
TEST(Simulator, FilteredPointsLikeTheRealOxfordScans) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const auto real = cfear::openScanSequence(dataPath("oxford_tiny"));
  SimulationParams p;
  p.length_m = 400;
  const SimulatedSequence sim(p);
  auto measure = [](const cfear::PolarScan& s, double& count, double& mean, double& mid_share,
                    double& zeros) {
    const auto kept = cfear::kStrongestBins(s, {});
    double sum = 0, mid = 0;
    for (const auto& k : kept) {
      const int v = s.row(k.azimuth)[k.bin];
      sum += v;
      mid += v >= 75 && v < 120;
    }
    count = kept.size();
    mean = sum / kept.size();
    mid_share = mid / kept.size();
    zeros = std::count(s.intensity.begin(), s.intensity.end(), 0) /
            static_cast<double>(s.intensity.size());
  };
  double real_min = 1e9, real_max = 0, real_mean = 0;
  for (std::size_t i = 0; i < real->size(); ++i) {
    double c, m, mid, z;
    measure(real->read(i), c, m, mid, z);
    real_min = std::min(real_min, c);
    real_max = std::max(real_max, c);
    real_mean += m / real->size();
    EXPECT_GT(mid, 0.8);  // the real scans: 84-89 % of filtered points have 75 <= I < 120
    EXPECT_NEAR(z, 0.35, 0.04);
  }
  for (std::size_t i = 20; i < 60; i += 8) {
    double c, m, mid, z;
    measure(sim.read(i), c, m, mid, z);
    EXPECT_GT(c, 0.9 * real_min) << "scan " << i;
    EXPECT_LE(c, real_max * 1.02) << "scan " << i;
    EXPECT_NEAR(m, real_mean, 10.0) << "scan " << i;
    EXPECT_GT(mid, 0.75) << "scan " << i;
    EXPECT_NEAR(z, 0.35, 0.04) << "scan " << i;
  }
}

// Along the real 9 km Oxford drive, the simulated ground truth keeps the profile's path
// length and heading changes.
TEST(Simulator, RealMotionProfileIsReproduced) {
  CFEAR_REQUIRE_DATA(kOxfordProfile);
  SimulationParams p;
  p.trajectory_file = dataPath(kOxfordProfile);
  const SimulatedSequence sim(p);
  const auto& gt = *sim.groundTruth();
  EXPECT_EQ(gt.size(), 8866u);
  EXPECT_NEAR(cfear::pathLength_m(gt), 9024.6, 9.0246);  // 0.1 %
  // The same drive chained straight from the file.
  const auto rows = cfear::readOxfordRadarOdometry(dataPath(kOxfordProfile));
  std::vector<std::int64_t> stamps;
  for (const auto& r : rows) stamps.push_back(r.destination_radar_timestamp_us);
  stamps.push_back(rows.back().source_radar_timestamp_us);
  const auto real = cfear::chainOxfordRadarOdometry(rows, stamps, "profile");
  EXPECT_NEAR(yawChange(gt), yawChange(real), 1e-3 * yawChange(real));
  EXPECT_NEAR(cfear::pathLength_m(gt), cfear::pathLength_m(real), 1e-3 * cfear::pathLength_m(real));
  // Scans every 250 ms, ground truth at the scan timestamps.
  EXPECT_EQ(gt[1].timestamp_us - gt[0].timestamp_us, 250000);
}

TEST(Simulator, GeneratedDriveHasStopsTurnsAndSpeedLimit) {
  const auto drive = cfear::sim::generateDrive({2000, 15, 7, false});
  EXPECT_NEAR(drive.length_m(), 2000, 1.0);
  double max_speed = 0, stopped_s = 0, max_rate = 0, total_turn = 0;
  const auto& s = drive.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].t_s - s[i - 1].t_s;
    const double v = std::hypot(s[i].x_m - s[i - 1].x_m, s[i].y_m - s[i - 1].y_m) / dt;
    max_speed = std::max(max_speed, v);
    stopped_s += v < 0.01 ? dt : 0;
    max_rate = std::max(max_rate, std::abs(s[i].yaw_rad - s[i - 1].yaw_rad) / dt);
    total_turn += std::abs(s[i].yaw_rad - s[i - 1].yaw_rad);
  }
  EXPECT_LE(max_speed, 15.0 + 1e-9);
  EXPECT_GT(max_speed, 10.0);
  EXPECT_GT(stopped_s, 2.0);
  EXPECT_GT(total_turn, cfear::kPi);  // several turns
  EXPECT_GT(max_rate, 0.3);           // some of them sharp (radius 8-20 m)
  const auto corridor = cfear::sim::generateDrive({500, 15, 7, true});
  EXPECT_EQ(corridor.samples().back().yaw_rad, 0.0);  // the tunnel is straight
}

TEST(Simulator, SensorMovesDuringTheSweep) {
  SimulationParams p = shortDrive("oxford", 200);
  p.length_m = 1000;
  const SimulatedSequence sim(p);
  ASSERT_GT(sim.size(), 150u);
  const auto scan = sim.read(150);
  const auto first = sim.simulator().poseAt(scan.azimuth_time_us.front());
  const auto last = sim.simulator().poseAt(scan.azimuth_time_us.back());
  const auto mid = sim.simulator().poseAt(scan.timestamp_us);
  EXPECT_GT(std::hypot(last.x_m - first.x_m, last.y_m - first.y_m), 0.5);  // about 2.5 m at 10 m/s
  // The per-scan ground truth is the pose at the scan timestamp (mid-sweep).
  const auto gt = cfear::Se2::fromMatrix((*sim.groundTruth())[150].pose);
  const auto origin = sim.simulator().poseAt(sim.read(0).timestamp_us);
  EXPECT_NEAR(std::hypot(gt.x_m, gt.y_m), std::hypot(mid.x_m - origin.x_m, mid.y_m - origin.y_m),
              1e-9);
}

TEST(Simulator, RejectsBadParameters) {
  SimulationParams p;
  p.length_m = -5;
  EXPECT_THROW(SimulatedSequence{p}, cfear::Error);
  EXPECT_THROW(cfear::sim::sceneFromName("moon"), cfear::Error);
  EXPECT_THROW(cfear::sim::sensorPreset("velodyne"), cfear::Error);
  cfear::test::TempFolder dir("badtraj");
  const std::string csv = (dir.path / "t.csv").string();
  std::ofstream(csv)
      << "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
         "destination_radar_timestamp\n1,0,abc,0,0,0,0,0,1,0\n";
  p.length_m = 100;
  p.trajectory_file = csv;
  try {
    SimulatedSequence s{p};
    FAIL() << "malformed trajectory accepted";
  } catch (const cfear::Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// Moving vehicles change what the radar sees between otherwise identical drives; the static
// world (and so every scan without vehicles) stays the same.
TEST(Simulator, MovingVehiclesAppearInTheScans) {
  SimulationParams still = shortDrive("oxford", 40);
  still.scene = cfear::sim::Scene::kHighway;
  SimulationParams busy = still;
  busy.radar.moving_vehicles = 30;
  const SimulatedSequence a(still), b(busy);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); i += 5)
    differing += a.read(i).intensity != b.read(i).intensity;
  EXPECT_GT(differing, 0u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ((*a.groundTruth())[i].pose, (*b.groundTruth())[i].pose);
}

TEST(Simulator, CorridorScansLookAlikeAlongTheTrack) {
  SimulationParams p = shortDrive("oxford", 60);
  p.scene = cfear::sim::Scene::kCorridor;
  p.length_m = 300;
  const SimulatedSequence sim(p);
  // Only the two tunnel walls: every filtered point lies 4 m to the side of the track.
  const auto scan = sim.read(40);
  std::size_t near_wall = 0, kept = 0;
  for (const auto& k : cfear::kStrongestBins(scan, {})) {
    const double r = scan.binRange_m(k.bin);
    const double lateral = std::abs(r * std::sin(scan.azimuth_rad[k.azimuth]));
    ++kept;
    near_wall += std::abs(lateral - 4.0) < 0.8;
  }
  EXPECT_GT(near_wall, 0.85 * kept);  // the rest: sidelobes, ghosts and noise above z_min
}

}  // namespace
