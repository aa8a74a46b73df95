// The RADIATE reader on the 18 real foggy scans of fog_6_0 (../shared/data/radiate_tiny_foggy),
// which come without ground truth: what the files themselves fix (shape, resolution, frame
// times), the odometry's motion checked against what a car on a road can do, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "cfear/angles.h"
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/config_text.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/timestamp.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::dataPath;
using cfear::test::errorOf;

namespace {

const char* kRadiate = "radiate_tiny_foggy";

// The error text `text` contains `part`.
::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(RadiateSequence, EighteenRealScansOfTheRightShape) {
  CFEAR_REQUIRE_DATA(kRadiate);
  EXPECT_EQ(cfear::detectDatasetKind(dataPath(kRadiate)), cfear::DatasetKind::kRadiate);
  const auto seq = cfear::openScanSequence(dataPath(kRadiate));
  EXPECT_EQ(seq->kind(), cfear::DatasetKind::kRadiate);
  EXPECT_FALSE(seq->groundTruth().has_value());
  ASSERT_EQ(seq->size(), 18u);
  EXPECT_EQ(seq->entry(0).name, "000001");
  EXPECT_EQ(seq->entry(17).name, "000018");
  // "Frame: 000001 Time: 1574859771.744660272": floored to whole microseconds.
  EXPECT_EQ(seq->entry(0).name_stamp_us, 1574859771744660);
  EXPECT_EQ(seq->entry(17).name_stamp_us, 1574859775933347);
  for (std::size_t i = 0; i < seq->size(); ++i) {
    const cfear::PolarScan scan = seq->read(i);
    ASSERT_EQ(scan.num_azimuths, 400) << i;
    ASSERT_EQ(scan.num_bins, 576) << i;
    EXPECT_EQ(scan.sensor, "CTS350-X");
    EXPECT_EQ(scan.name, seq->entry(i).name);
    // The SDK's range_res and 576 cells: 100 m of range.
    EXPECT_DOUBLE_EQ(scan.range_resolution_m, 0.173611);
    EXPECT_NEAR(scan.num_bins * scan.range_resolution_m, 100.0, 1e-3);
    // 400 evenly spaced azimuths per turn, at the centres of their sectors.
    EXPECT_DOUBLE_EQ(scan.azimuth_rad.front(), cfear::kPi / 400);
    for (int a = 1; a < scan.num_azimuths; ++a)
      ASSERT_NEAR(scan.azimuth_rad[a] - scan.azimuth_rad[a - 1], cfear::kTwoPi / 400, 1e-12);
    // The frame time is the last azimuth's, the sweep 0.25 s, the scan stamped mid-sweep.
    EXPECT_EQ(scan.azimuth_time_us.back(), seq->entry(i).name_stamp_us);
    EXPECT_NEAR(scan.sweepDuration_s(), 0.25, 1e-6);
    EXPECT_EQ(scan.timestamp_us, cfear::midSweepTimestamp(scan.azimuth_time_us));
    EXPECT_EQ(scan.azimuth_time_us.back() - scan.timestamp_us, 124687);
  }
  // The scans are real radar returns, not blank: the brightest bin of scan 1 (checked with
  // an independent decoder, OpenCV) is 163.
  const cfear::PolarScan first = seq->read(0);
  const cv::Mat image = cv::imread(seq->entry(0).path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.rows, 576);
  ASSERT_EQ(image.cols, 400);
  int brightest = 0;
  for (int b = 0; b < 576; ++b)
    for (int a = 0; a < 400; ++a) {
      ASSERT_EQ(first.row(a)[b], image.at<std::uint8_t>(b, a)) << "bin " << b << " azimuth " << a;
      brightest = std::max(brightest, static_cast<int>(first.row(a)[b]));
    }
  EXPECT_EQ(brightest, 163);
}

TEST(RadiateSequence, FrameTimesGiveTheFourHertzScanPeriod) {
  CFEAR_REQUIRE_DATA(kRadiate);
  const auto seq = cfear::openScanSequence(dataPath(kRadiate), cfear::DatasetKind::kRadiate);
  ASSERT_EQ(seq->size(), 18u);
  double sum_s = 0;
  for (std::size_t i = 1; i < seq->size(); ++i) {
    const double period_s = 1e-6 * (seq->entry(i).name_stamp_us - seq->entry(i - 1).name_stamp_us);
    // Strictly increasing, each step one turn of a 4 Hz sensor (host-stamped: 0.233..0.255 s).
    EXPECT_GT(period_s, 0.22) << "frame " << i + 1;
    EXPECT_LT(period_s, 0.27) << "frame " << i + 1;
    sum_s += period_s;
  }
  // 1574859775.933347134 - 1574859771.744660272 over 17 periods.
  EXPECT_NEAR(sum_s / 17, 0.246393, 1e-6);
}

TEST(RadiateTime, ParsedDigitByDigit) {
  std::int64_t t = 0;
  ASSERT_TRUE(cfear::parseRadiateTime_ns("1574859771.744660272", t));
  EXPECT_EQ(t, 1574859771744660272);  // a double would give ...771744660224
  ASSERT_TRUE(cfear::parseRadiateTime_ns("1574859772.696168000", t));
  EXPECT_EQ(t, 1574859772696168000);
  // Fewer than nine digits count nanoseconds (the recorder dropped leading zeros; the SDK
  // pads them back): ".5123" is 5123 ns, not 0.5123 s.
  ASSERT_TRUE(cfear::parseRadiateTime_ns("1574859772.5123", t));
  EXPECT_EQ(t, 1574859772000005123);
  ASSERT_TRUE(cfear::parseRadiateTime_ns("0.0", t));
  EXPECT_EQ(t, 0);
  // The +-2^62 ns limit of cfear/timestamp.h: 4611686018.427387903 s is the last accepted.
  ASSERT_TRUE(cfear::parseRadiateTime_ns("4611686018.427387903", t));
  EXPECT_EQ(t, cfear::kMaxAbsTimestamp_ns);
  for (const char* bad :
       {"4611686018.427387904", "4611686019.0", "99999999999999999999.1", "", "1574859771",
        "1574859771.", ".744660272", "-1574859771.744660272", "+1574859771.744660272",
        "1574859771.7446602721", "1574859771.74466O272", "1574859771.744 660272", "1e9.0"})
    EXPECT_FALSE(cfear::parseRadiateTime_ns(bad, t)) << "'" << bad << "'";
}

// The odometry over the 18 scans (no ground truth exists for them): first what any car on a
// road must satisfy, then the motion as measured here, as a regression band that is NOT ground
// truth (docs/datasets.md, "RADIATE"): 42.6 m forward, 0.5 m to the right, a steady 5.0 degree
// right turn, 10.2 m/s on average. Changing z_min (50, 70), k (20) or switching motion
// compensation off moves the totals by at most 0.5 m and 0.1 degree.
TEST(RadiateSequence, OdometryFindsPlausibleForwardMotion) {
  CFEAR_REQUIRE_DATA(kRadiate);
  const auto seq = cfear::openScanSequence(dataPath(kRadiate));
  ASSERT_EQ(seq->size(), 18u);
  cfear::ConfigSources sources;  // the default preset, cfear-ctf-s10, for this dataset
  sources.dataset = seq->kind();
  const cfear::OdometryConfig config = cfear::layeredConfig(sources);
  EXPECT_EQ(config.preset, "cfear-ctf-s10");
  cfear::RadarOdometry odometry(config);
  std::size_t fallbacks = 0;
  for (std::size_t i = 0; i < seq->size(); ++i)
    fallbacks += odometry.process(seq->read(i)).fallback;
  EXPECT_EQ(fallbacks, 0u) << "every registration should be accepted on these scans";
  const cfear::Trajectory& poses = odometry.trajectory();
  ASSERT_EQ(poses.size(), 18u);
  double path_m = 0, previous_speed_mps = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const cfear::Se2 step = cfear::between(cfear::Se2::fromMatrix(poses[i - 1].pose),
                                           cfear::Se2::fromMatrix(poses[i].pose));
    const double dt_s = 1e-6 * (poses[i].timestamp_us - poses[i - 1].timestamp_us);
    const double speed_mps = std::hypot(step.x_m, step.y_m) / dt_s;
    // 30 m/s (108 km/h) is just below the UK's highest limit (70 mph, 31.3 m/s) and far above
    // what a car drives in fog on a road lined with buildings; the GPS of the same drive a
    // minute later says 10-12.6 m/s. A failed registration shows as a jump well beyond it.
    EXPECT_LT(speed_mps, 30.0) << "step " << i;
    // Forward in every step (the azimuth convention puts x forward), hardly sideways: a car
    // does not slip. Measured |y| / x <= 0.053, mostly to the left (mean -0.025 while turning
    // right: the travel runs 1.4 degrees left of azimuth 0, a mounting yaw or azimuth offset
    // that these scans cannot settle; docs/datasets.md).
    EXPECT_GT(step.x_m, 0.0) << "step " << i;
    EXPECT_LT(std::abs(step.y_m), 0.1 * step.x_m) << "step " << i;
    // Heading changes by at most a few degrees per quarter second at city speed (here 0.12 to
    // 0.43 degrees, all to the right).
    EXPECT_LT(std::abs(step.yaw_rad), cfear::radiansFromDegrees(3.0)) << "step " << i;
    // Once motion compensation has a velocity, from step 4 to step 5 on, speed changes by less
    // than 1 m/s per scan (4 m/s^2); measured 9.0-10.4 m/s. The first three steps (12.1, 14.0, 11.9
    // m/s) are not held to it: without compensation they read 12.1, 11.6, 11.3, 10.7, so
    // the 14.0 is the first compensation's error, not the car.
    if (i >= 5) {
      EXPECT_LT(std::abs(speed_mps - previous_speed_mps), 1.0) << "step " << i;
    }
    previous_speed_mps = speed_mps;
    path_m += std::hypot(step.x_m, step.y_m);
  }
  const cfear::Se2 total = cfear::Se2::fromMatrix(poses.back().pose);
  EXPECT_LT(std::abs(total.y_m), std::abs(total.x_m));
  EXPECT_NEAR(total.x_m, 42.6, 1.0);
  EXPECT_NEAR(total.y_m, 0.5, 0.5);
  EXPECT_NEAR(cfear::degreesFromRadians(total.yaw_rad), 5.0, 1.0);  // positive: to the right
  const double duration_s = 1e-6 * (poses.back().timestamp_us - poses.front().timestamp_us);
  EXPECT_NEAR(duration_s, 4.189, 0.001);
  EXPECT_NEAR(path_m / duration_s, 10.2, 0.3);
}

// A RADIATE folder built from scratch for the bad-input cases.
struct RadiateFolder {
  cfear::test::TempFolder dir{"radiate"};
  RadiateFolder() { fs::create_directories(dir.path / "Navtech_Polar"); }
  std::string png(const std::string& frame) const {
    return (dir.path / "Navtech_Polar" / (frame + ".png")).string();
  }
  void writePng(const std::string& frame, int rows = 576, int cols = 400) const {
    cv::Mat image(rows, cols, CV_8UC1, cv::Scalar(30));
    image.at<std::uint8_t>(100, 7) = 200;
    ASSERT_TRUE(cv::imwrite(png(frame), image));
  }
  std::string list() const { return (dir.path / "Navtech_Polar.txt").string(); }
  void writeList(const std::string& text) const { std::ofstream(list()) << text; }
};

TEST(RadiateSequence, ReadsAFolderItDidNotComeWith) {
  RadiateFolder f;
  f.writePng("000001");
  f.writePng("000002");
  f.writeList(
      "Frame: 000001 Time: 1574859771.744660272\nFrame: 000002 Time: 1574859771.977525228\n\n");
  const auto seq = cfear::openScanSequence(f.dir.str());
  EXPECT_EQ(seq->kind(), cfear::DatasetKind::kRadiate);
  ASSERT_EQ(seq->size(), 2u);
  const cfear::PolarScan scan = seq->read(1);
  EXPECT_EQ(scan.row(7)[100], 200);  // column 7, row 100 of the image
  EXPECT_EQ(scan.row(7)[99], 30);
  EXPECT_EQ(scan.azimuth_time_us.back(), 1574859771977525);
  EXPECT_EQ(scan.azimuth_time_us.front(), 1574859771977525 - 399 * 625);
}

TEST(RadiateSequence, BadInputIsOneErrorNamingTheFile) {
  {  // truncated PNG
    RadiateFolder f;
    f.writePng("000001");
    f.writeList("Frame: 000001 Time: 1574859771.744660272\n");
    fs::resize_file(f.png("000001"), fs::file_size(f.png("000001")) / 2);
    const auto seq = cfear::openScanSequence(f.dir.str());
    const std::string e = errorOf([&] { seq->read(0); });
    EXPECT_TRUE(contains(e, f.png("000001") + ": "));
    EXPECT_TRUE(contains(e, "truncated"));
  }
  {  // wrong size: a row too many
    RadiateFolder f;
    f.writePng("000001", 577, 400);
    f.writeList("Frame: 000001 Time: 1574859771.744660272\n");
    const auto seq = cfear::openScanSequence(f.dir.str());
    EXPECT_EQ(errorOf([&] { seq->read(0); }),
              f.png("000001") +
                  ": image is 577 x 400; RADIATE polar scans are 576 range rows x 400 azimuth "
                  "columns");
  }
  {  // non-monotonic and duplicate times
    RadiateFolder f;
    f.writePng("000001");
    f.writePng("000002");
    f.writeList(
        "Frame: 000001 Time: 1574859771.977525228\nFrame: 000002 Time: 1574859771.744660272\n");
    EXPECT_EQ(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
              f.list() +
                  ":2: non-monotonic time 1574859771.744660272 for frame 000002 (previous "
                  "1574859771.977525228, frame 000001)");
    f.writeList(
        "Frame: 000001 Time: 1574859771.977525228\nFrame: 000002 Time: 1574859771.977525228\n");
    EXPECT_TRUE(contains(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
                         f.list() + ":2: duplicate time 1574859771.977525228"));
  }
  {  // a frame listed without its PNG
    RadiateFolder f;
    f.writePng("000001");
    f.writeList(
        "Frame: 000001 Time: 1574859771.744660272\nFrame: 000002 Time: 1574859771.977525228\n");
    EXPECT_EQ(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
              f.list() + ":2: frame 000002 is listed but Navtech_Polar/000002.png is missing");
  }
  {  // malformed lines
    RadiateFolder f;
    f.writePng("000001");
    f.writeList("Frame: 000001 Time: 1574859771,744660272\n");
    EXPECT_EQ(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
              f.list() + ":1: '1574859771,744660272' is not a time <seconds>.<nanoseconds>");
    f.writeList("000001 1574859771.744660272\n");
    EXPECT_EQ(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
              f.list() + ":1: expected 'Frame: <number> Time: <seconds>.<nanoseconds>'");
    f.writeList("Frame: ../x Time: 1574859771.744660272\n");
    EXPECT_EQ(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
              f.list() + ":1: '../x' is not a frame number");
  }
  {  // an empty list
    RadiateFolder f;
    f.writeList("");
    EXPECT_TRUE(contains(errorOf([&] { cfear::openScanSequence(f.dir.str()); }),
                         "no radar scans found in the radiate layout"));
  }
}

}  // namespace
