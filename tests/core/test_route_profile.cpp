// Real routes for the simulator from every trajectory file kind: the poses, lengths and
// headings of the real drives (computed here straight from the files' rows), the same drive
// from three files agreeing, the simulated ground truth at the route's poses, the names the
// results are filed under, and one-line errors for files that are not routes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "cfear/run/input_spec.h"
#include "cfear/sim/route_profile.h"
#include "cfear/sim/simulated_sequence.h"
#include "test_data.h"

namespace {

using cfear::sim::MotionProfile;
using cfear::sim::RouteFileKind;
using cfear::test::dataPath;
using cfear::test::errorOf;

// boreas-2021-09-02-11-42 three times: Boreas' own radar poses (4134 frames) and the seed
// paper's job 22 on the same sequence, in KITTI (3 decimals) and benchmark (5 decimals) form.
const char* kBoreasCsv = "boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv";
const char* kBoreasJob = "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_22";
const char* kBoreasJobKitti =
    "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_22/gt/01.txt";
const char* kBoreasJobBenchmark =
    "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_22/gt/boreas/"
    "boreas-2021-09-02-11-4201.txt";
// MulRan KAIST01 (job 1 of the MulRan runs, 3263 frames).
const char* kMulranKitti = "cfear_2024_all_p2d/mulran_cfear-3-p2d_2024-03-25_1331/job_1/gt/01.txt";
const char* kOxfordCsv = "oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv";

std::vector<std::vector<double>> numbersPerLine(const std::string& path, char separator,
                                                bool skip_header) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  if (skip_header) std::getline(in, line);
  while (std::getline(in, line)) {
    if (separator != ' ')
      for (char& c : line)
        if (c == separator) c = ' ';
    std::istringstream fields(line);
    std::vector<double> row;
    for (double v; fields >> v;) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

double sampleYawChange(const MotionProfile& profile) {
  double sum = 0;
  const auto& s = profile.samples();
  for (std::size_t i = 1; i < s.size(); ++i) sum += std::abs(s[i].yaw_rad - s[i - 1].yaw_rad);
  return sum;
}

void expectAtOrigin(const MotionProfile& profile) {
  ASSERT_FALSE(profile.samples().empty());
  const auto& first = profile.samples().front();
  EXPECT_EQ(first.t_s, 0.0);
  EXPECT_NEAR(first.x_m, 0.0, 1e-9);
  EXPECT_NEAR(first.y_m, 0.0, 1e-9);
  EXPECT_NEAR(first.yaw_rad, 0.0, 1e-9);
}

// The mean angle between the direction of travel and the sensor's x axis, over frames that
// move at least 1 m (a radar bolted straight on a car: about 0).
double meanTravelAngle_rad(const MotionProfile& profile) {
  double sum = 0, weight = 0;
  const auto& s = profile.samples();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const cfear::Se2 step = cfear::between({s[k - 1].x_m, s[k - 1].y_m, s[k - 1].yaw_rad},
                                           {s[k].x_m, s[k].y_m, s[k].yaw_rad});
    const double d = std::hypot(step.x_m, step.y_m);
    if (d < 1.0) continue;
    sum += d * std::atan2(step.y_m, step.x_m);
    weight += d;
  }
  return sum / weight;
}

// The radar poses of Boreas: the profile is the Boreas reader's ground truth, and its length
// the planar length of the drive in the first radar frame, computed here from the CSV's
// columns with pyboreas' rotation C = (Rz(heading) Ry(pitch) Rx(roll))^T.
TEST(RouteProfile, BoreasRadarPoses) {
  CFEAR_REQUIRE_DATA(kBoreasCsv);
  const std::string csv = dataPath(kBoreasCsv);
  EXPECT_EQ(cfear::sim::detectRouteFile(csv), RouteFileKind::kBoreasRadarPoses);
  const MotionProfile route = cfear::sim::profileFromRouteFile(csv);
  ASSERT_EQ(route.samples().size(), 4134u);  // one pose per radar frame
  expectAtOrigin(route);
  EXPECT_DOUBLE_EQ(route.samples()[4133].t_s, 4133 * 0.25);

  const auto rows = numbersPerLine(csv, ',', true);
  ASSERT_EQ(rows.size(), 4134u);
  auto rotation = [](const std::vector<double>& r) {  // columns roll 7, pitch 8, heading 9
    return Eigen::Matrix3d((Eigen::AngleAxisd(r[9], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r[8], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r[7], Eigen::Vector3d::UnitX()))
                               .toRotationMatrix()
                               .transpose());
  };
  const Eigen::Matrix3d C0 = rotation(rows[0]);
  const Eigen::Vector3d t0(rows[0][1], rows[0][2], rows[0][3]);
  double planar_m = 0, horizontal_m = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Eigen::Vector3d t(rows[k][1], rows[k][2], rows[k][3]);
    const Eigen::Vector3d in_first = C0.transpose() * (t - t0);
    planar_m += std::hypot(in_first.x() - previous.x(), in_first.y() - previous.y());
    horizontal_m += std::hypot(rows[k][1] - rows[k - 1][1], rows[k][2] - rows[k - 1][2]);
    previous = in_first;
  }
  EXPECT_NEAR(route.length_m(), planar_m, 1e-6 * planar_m);
  // The first frame is tilted by under 2 degrees: the planar route keeps the driven length.
  EXPECT_NEAR(route.length_m(), horizontal_m, 2e-3 * horizontal_m);
  EXPECT_GT(route.length_m(), 2000.0);  // several km of real driving
  // The same as the Boreas sequence reader's ground truth of these scans.
  std::vector<std::int64_t> stamps;
  const auto pose_rows = cfear::readBoreasRadarPoses(csv);
  for (const auto& r : pose_rows) stamps.push_back(r.gps_time_us);
  const auto gt = cfear::boreasPlanarTrajectory(pose_rows, stamps, csv);
  EXPECT_NEAR(route.length_m(), cfear::pathLength_m(gt), 1e-9 * planar_m);

  const MotionProfile cut = cfear::sim::profileFromRouteFile(csv, 0.25, 300);
  ASSERT_EQ(cut.samples().size(), 300u);
  EXPECT_EQ(cut.samples()[299].x_m, route.samples()[299].x_m);
}

// MulRan's KITTI poses (UTM, z up): the planar route has the rows' own xy path length, to
// rounding, although each printed rotation is off by up to 5e-4 per entry.
TEST(RouteProfile, KittiPosesOfAMulranRun) {
  CFEAR_REQUIRE_DATA(kMulranKitti);
  const std::string path = dataPath(kMulranKitti);
  EXPECT_EQ(cfear::sim::detectRouteFile(path), RouteFileKind::kKittiPoses);
  const MotionProfile route = cfear::sim::profileFromRouteFile(path);
  const auto rows = numbersPerLine(path, ' ', false);
  ASSERT_EQ(rows.size(), 3263u);
  ASSERT_EQ(route.samples().size(), rows.size());
  const auto& first = route.samples().front();
  EXPECT_EQ(first.x_m, 0.0);  // exactly: t_0 - t_0
  EXPECT_EQ(first.y_m, 0.0);
  EXPECT_NEAR(first.yaw_rad, 0.0, 1e-12);
  double length_m = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    length_m += std::hypot(rows[k][3] - rows[k - 1][3], rows[k][7] - rows[k - 1][7]);
  EXPECT_NEAR(route.length_m(), length_m, 1e-9 * length_m);
  EXPECT_GT(route.length_m(), 5000.0);  // KAIST01: several km
  EXPECT_NEAR(meanTravelAngle_rad(route), 0.0, 0.005);
  // Each pose's distance from the start is the rows' distance from the first row.
  for (std::size_t k : {100u, 1000u, 3262u}) {
    const auto& s = route.samples()[k];
    EXPECT_NEAR(std::hypot(s.x_m, s.y_m),
                std::hypot(rows[k][3] - rows[0][3], rows[k][7] - rows[0][7]), 1e-6);
  }
  // The heading changes are the rows' (atan2 of the printed rotation's first column).
  double turned = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    turned += std::abs(std::remainder(
        std::atan2(rows[k][4], rows[k][0]) - std::atan2(rows[k - 1][4], rows[k - 1][0]),
        cfear::kTwoPi));
  EXPECT_NEAR(sampleYawChange(route), turned, 1e-3 * turned);
}

// One drive, three files: Boreas' radar poses and the seed paper's KITTI and benchmark
// ground truth of the same sequence give the same drive: the same frames, step lengths and
// heading changes. The paper's two files agree with each other to their print precision;
// against Boreas' file their positions are turned by 1.3 degrees about the start while the
// headings are not: in the paper's ground truth the radar moves at 1.2 degrees to its x axis.
TEST(RouteProfile, OneBoreasDriveFromThreeFiles) {
  CFEAR_REQUIRE_DATA(kBoreasCsv);
  CFEAR_REQUIRE_DATA(kBoreasJob);
  EXPECT_EQ(cfear::sim::detectRouteFile(dataPath(kBoreasJobBenchmark)),
            RouteFileKind::kBoreasBenchmark);
  const MotionProfile csv = cfear::sim::profileFromRouteFile(dataPath(kBoreasCsv));
  const MotionProfile kitti = cfear::sim::profileFromRouteFile(dataPath(kBoreasJobKitti));
  const MotionProfile benchmark = cfear::sim::profileFromRouteFile(dataPath(kBoreasJobBenchmark));
  ASSERT_EQ(kitti.samples().size(), 4134u);
  ASSERT_EQ(benchmark.samples().size(), 4134u);
  expectAtOrigin(kitti);
  expectAtOrigin(benchmark);
  double kitti_vs_benchmark_m = 0;
  for (std::size_t k = 0; k < kitti.samples().size(); ++k) {
    const auto &b = benchmark.samples()[k], &c = kitti.samples()[k];
    kitti_vs_benchmark_m = std::max(kitti_vs_benchmark_m, std::hypot(b.x_m - c.x_m, b.y_m - c.y_m));
    EXPECT_NEAR(b.yaw_rad, c.yaw_rad, 1.5e-3) << "pose " << k;  // 3 decimals of rotation
  }
  EXPECT_LT(kitti_vs_benchmark_m, 1.0);

  const auto &a = csv.samples(), &b = benchmark.samples();
  double cross = 0, dot = 0;  // the rotation about the start that best maps a onto b
  for (std::size_t k = 0; k < a.size(); ++k) {
    cross += a[k].x_m * b[k].y_m - a[k].y_m * b[k].x_m;
    dot += a[k].x_m * b[k].x_m + a[k].y_m * b[k].y_m;
  }
  const double turn_rad = std::atan2(cross, dot);
  EXPECT_NEAR(turn_rad, 0.0225, 0.002);
  double worst_m = 0, worst_step_m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Eigen::Vector2d turned =
        Eigen::Rotation2Dd(turn_rad) * Eigen::Vector2d(a[k].x_m, a[k].y_m);
    worst_m = std::max(worst_m, std::hypot(turned.x() - b[k].x_m, turned.y() - b[k].y_m));
    EXPECT_NEAR(a[k].yaw_rad, b[k].yaw_rad, 5e-3) << "pose " << k;
    if (k > 0)
      worst_step_m = std::max(
          worst_step_m, std::abs(std::hypot(a[k].x_m - a[k - 1].x_m, a[k].y_m - a[k - 1].y_m) -
                                 std::hypot(b[k].x_m - b[k - 1].x_m, b[k].y_m - b[k - 1].y_m)));
  }
  EXPECT_LT(worst_m, 2.0);       // over a drive that reaches 2.3 km from the start
  EXPECT_LT(worst_step_m, 0.1);  // per 0.25 s frame
  EXPECT_NEAR(benchmark.length_m(), csv.length_m(), 1e-3 * csv.length_m());
  EXPECT_NEAR(kitti.length_m(), csv.length_m(), 2e-3 * csv.length_m());
  EXPECT_NEAR(meanTravelAngle_rad(csv), 0.0, 0.005);
  EXPECT_NEAR(meanTravelAngle_rad(benchmark), 0.0207, 0.003);
  EXPECT_NEAR(meanTravelAngle_rad(kitti), 0.0207, 0.003);
}

// A simulated drive along a real route: scan k is taken at the route's pose k, so the
// ground truth is the route's first poses.
TEST(RouteProfile, SimulatedScansAreTakenAtTheRoutesPoses) {
  CFEAR_REQUIRE_DATA(kMulranKitti);
  const std::string path = dataPath(kMulranKitti);
  cfear::sim::SimulationParams params;
  params.trajectory_file = path;
  params.max_scans = 40;
  const cfear::sim::SimulatedSequence sim(params);
  ASSERT_EQ(sim.size(), 40u);
  const auto& gt = *sim.groundTruth();
  const auto rows = numbersPerLine(path, ' ', false);
  const MotionProfile route = cfear::sim::profileFromRouteFile(path);
  for (std::size_t k = 0; k < gt.size(); ++k) {
    const cfear::Se2 p = cfear::Se2::fromMatrix(gt[k].pose);
    const auto& s = route.samples()[k];
    EXPECT_NEAR(p.x_m, s.x_m, 1e-9) << "scan " << k;
    EXPECT_NEAR(p.y_m, s.y_m, 1e-9) << "scan " << k;
    EXPECT_NEAR(p.yaw_rad, s.yaw_rad, 1e-9) << "scan " << k;
    EXPECT_NEAR(std::hypot(p.x_m, p.y_m),
                std::hypot(rows[k][3] - rows[0][3], rows[k][7] - rows[0][7]), 1e-6);
  }
  EXPECT_EQ(gt[1].timestamp_us - gt[0].timestamp_us, 250000);  // the real 4 Hz replayed
  const auto scan = sim.read(39);
  EXPECT_EQ(scan.num_azimuths, 400);
  EXPECT_EQ(scan.azimuth_time_us.size(), 400u);
}

// The Oxford route is read as before: the one entry point gives profileFromOxfordOdometry's
// samples bit for bit.
TEST(RouteProfile, OxfordRouteUnchanged) {
  CFEAR_REQUIRE_DATA(kOxfordCsv);
  const std::string csv = dataPath(kOxfordCsv);
  EXPECT_EQ(cfear::sim::detectRouteFile(csv), RouteFileKind::kOxfordRadarOdometry);
  const auto a = cfear::sim::profileFromRouteFile(csv, 0.25, 500).samples();
  const auto b = cfear::sim::profileFromOxfordOdometry(csv, 0.25, 500).samples();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].t_s, b[k].t_s);
    EXPECT_EQ(a[k].x_m, b[k].x_m);
    EXPECT_EQ(a[k].y_m, b[k].y_m);
    EXPECT_EQ(a[k].yaw_rad, b[k].yaw_rad);
  }
}

// Files that are not routes: one line naming the file and the problem, from the entry point
// and from a simulated drive along them.
TEST(RouteProfile, BadFilesGiveOneLineNamingTheFile) {
  cfear::test::TempFolder dir("badroute");
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir.path / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const std::string kitti_row = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  const struct {
    std::string path, expected;
  } cases[] = {
      {write("empty.txt", ""), "empty route file"},
      {write("blank.txt", "\n  \n"), "empty route file"},
      {write("five.txt", "1 2 3 4 5\n1 2 3 4 5\n"), "5 numbers on the first line"},
      {write("nan.txt", kitti_row + "1 0 0 nan 0 1 0 0 0 0 1 0\n"), "nan.txt:2: 'nan' is not"},
      {write("short.txt", kitti_row + kitti_row + "1 0 0 0 0\n"), "short.txt:3: expected 12"},
      {write("tum.txt", "0.0 1 2 3 0 0 0 1\n"), "a TUM trajectory"},
      {write("other.csv", "time,x,y\n1,2,3\n"), "a CSV file with another header"},
      {write("one.txt", kitti_row), "at least two poses, found 1"},
      {write("scaled.txt", kitti_row + "2 0 0 0 0 2 0 0 0 0 2 0\n"), "not orthonormal"},
      {write("bench.txt", "1000 " + kitti_row + "900 " + kitti_row), "does not increase"},
      {write("poses.csv", "GPSTime,easting,northing,altitude\n1,nan,0,0,0,0,0,0,0,0\n"),
       "poses.csv:2"},
      {(dir.path / "missing.txt").string(), "cannot open"},
      {dir.str(), "a folder, not a route file"},
  };
  for (const auto& c : cases) {
    const std::string message = errorOf([&] { cfear::sim::profileFromRouteFile(c.path, 0.25, 0); });
    EXPECT_NE(message.find(c.path), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    cfear::sim::SimulationParams params;
    params.trajectory_file = c.path;
    EXPECT_EQ(errorOf([&] { cfear::sim::SimulatedSequence{params}; }), message);
  }
}

TEST(RouteProfile, SpecNamesTheRoute) {
  const auto spec = cfear::parseInputSpec("sim-along:/data/runs/job_1/gt/01.txt@kaist01");
  ASSERT_TRUE(spec.simulation);
  EXPECT_EQ(spec.simulation->trajectory_file, "/data/runs/job_1/gt/01.txt");
  EXPECT_EQ(spec.simulation->route_name, "kaist01");
  EXPECT_EQ(cfear::inputLabel(spec), "sim_along_kaist01");
  // An '@' in a folder's name is part of the path.
  const auto folder_at = cfear::parseInputSpec("sim-along:/data/a@b/01.txt");
  EXPECT_EQ(folder_at.simulation->trajectory_file, "/data/a@b/01.txt");
  EXPECT_EQ(folder_at.simulation->route_name, "");
  for (const char* bad :
       {"sim-along:", "sim-along:@name", "sim-along:f.txt@", "sim-along:f@a b", "sim-along:f@.."})
    EXPECT_NE(errorOf([&] { cfear::parseInputSpec(bad); }).find(bad), std::string::npos) << bad;
}

// Names for the results: stable (from the path alone) and distinct for the runs' files that
// share the stem 01.
TEST(RouteProfile, RouteNamesAreDistinct) {
  const std::string runs = "/d/cfear_2024_all_p2d/";
  EXPECT_EQ(cfear::routeName(runs + "boreas_cfear-3-p2d_2024-03-25_1229/job_1/gt/01.txt"),
            "boreas_cfear-3-p2d_2024-03-25_1229_job_1");
  EXPECT_EQ(cfear::routeName(runs + "mulran_cfear-3-p2d_2024-03-25_1331/job_1/gt/01.txt"),
            "mulran_cfear-3-p2d_2024-03-25_1331_job_1");
  EXPECT_EQ(cfear::routeName(runs + "mulran_cfear-3-p2d_2024-03-25_1331/job_1/est/01.txt"),
            "mulran_cfear-3-p2d_2024-03-25_1331_job_1_est");
  EXPECT_EQ(cfear::routeName("/d/cfear_eval_oracle/oxford_cfear-3-p2d_job1/gt/07.txt"),
            "oxford_cfear-3-p2d_job1_07");
  EXPECT_EQ(cfear::routeName(runs + "boreas_x/job_22/gt/boreas/boreas-2021-09-02-11-4201.txt"),
            "boreas-2021-09-02-11-4201");
  EXPECT_EQ(cfear::routeName("/d/boreas-2021-09-02-11-42/applanix/radar_poses.csv"),
            "boreas-2021-09-02-11-42");
  EXPECT_EQ(cfear::routeName("/d/boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv"),
            "boreas-2021-09-02-11-42_radar_poses");
  // Oxford's labels as before.
  cfear::sim::SimulationParams oxford;
  oxford.trajectory_file = "/d/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv";
  EXPECT_EQ(cfear::inputLabel(cfear::simulatedInput(oxford)),
            "sim_along_2019-01-10-11-46-21_radar_odometry");
  oxford.scene = cfear::sim::Scene::kHighway;
  oxford.seed = 3;
  EXPECT_EQ(cfear::inputLabel(cfear::simulatedInput(oxford)),
            "sim_highway_along_2019-01-10-11-46-21_radar_odometry_seed3");
}

}  // namespace
