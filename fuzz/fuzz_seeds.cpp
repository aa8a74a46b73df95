// cfear_fuzz_seeds OUT_DIR [KITTI_FILE]: writes the small synthetic seeds of every fuzz target
// into OUT_DIR/<target>/ and the dictionaries into OUT_DIR/<target>.dict, made with the
// library's own writers wherever it has one (encodeNavtechPng, writeTrajectory,
// ScanReportCsvWriter, configToText), so the seeds are what the readers are meant to read.
// With KITTI_FILE (a real trajectory), its first poses are also written in the TUM and Boreas
// formats. tools/fuzz.sh runs it and adds the real files of ../shared/data itself.
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cfear/angles.h"
#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/navtech_png.h"
#include "cfear/datasets/ros_messages.h"
#include "cfear/error.h"
#include "cfear/io/scan_report_csv.h"
#include "cfear/io/surface_pcd_stream.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/odometry/config_text.h"
#include "cfear/odometry/odometry_config.h"
#include "datasets/cdr.h"

namespace {

std::string out_dir;

std::string folder(const std::string& target) {
  const std::string dir = out_dir + "/" + target;
  mkdir(dir.c_str(), 0755);
  return dir;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw cfear::Error(path, "cannot write seed");
}

// A seed for a harness that reads a selector byte first.
void writeSelected(const std::string& path, std::uint8_t selector, const std::string& bytes) {
  writeFile(path, std::string(1, static_cast<char>(selector)) + bytes);
}

// A libFuzzer dictionary: one quoted token per line, bytes outside printable ASCII escaped.
void writeDictionary(const std::string& target, const std::set<std::string>& tokens) {
  std::string text;
  for (const auto& token : tokens) {
    text += '"';
    for (const unsigned char c : token) {
      char escaped[8];
      if (c == '"' || c == '\\' || c < 0x20 || c >= 0x7f) {
        std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
        text += escaped;
      } else {
        text += static_cast<char>(c);
      }
    }
    text += "\"\n";
  }
  writeFile(out_dir + "/" + target + ".dict", text);
}

// A scan with Oxford-like metadata: 625 us per azimuth, the encoder counts of a whole turn (14
// per azimuth for 400), the mid-sweep stamp (validatePolarScan wants all three).
cfear::PolarScan syntheticScan(int azimuths, int bins) {
  cfear::PolarScan scan;
  scan.num_azimuths = azimuths;
  scan.num_bins = bins;
  scan.range_resolution_m = 0.0438;
  for (int a = 0; a < azimuths; ++a) {
    scan.azimuth_time_us.push_back(1547131046353776 + 625 * a);
    scan.azimuth_rad.push_back(cfear::kTwoPi *
                               (a * cfear::kNavtechEncoderCountsPerTurn / azimuths) /
                               cfear::kNavtechEncoderCountsPerTurn);
    scan.valid.push_back(a % 7 != 3);
    for (int b = 0; b < bins; ++b) scan.intensity.push_back(static_cast<std::uint8_t>(a * 31 + b));
  }
  scan.timestamp_us = cfear::midSweepTimestamp(scan.azimuth_time_us);
  return scan;
}

std::string navtechPng(int azimuths, int bins) {
  const std::string path = out_dir + "/scratch.png";
  cfear::encodeNavtechPng(syntheticScan(azimuths, bins), path);
  std::string bytes = readFile(path);
  std::remove(path.c_str());
  return bytes;
}

std::string encodePng(const cv::Mat& image) {
  std::vector<std::uint8_t> png;
  cv::imencode(".png", image, png);
  return std::string(png.begin(), png.end());
}

void navtechPngSeeds() {
  const std::string dir = folder("fuzz_navtech_png");
  writeSelected(dir + "/oxford_2rows", 0, navtechPng(2, cfear::kOxfordBins));
  writeSelected(dir + "/boreas_cir304_2rows", 1, navtechPng(2, cfear::kBoreasCir304Bins));
  writeSelected(dir + "/boreas_ras6_2rows", 1, navtechPng(2, cfear::kBoreasRas6Bins));
  cv::Mat mulran(cfear::kMulranBins, cfear::kMulranAzimuths, CV_8UC1);
  cv::randu(mulran, 0, 64);
  writeSelected(dir + "/mulran_polar", 2, encodePng(mulran));
  writeSelected(dir + "/navtech_8bins", 3, navtechPng(6, 8));
  writeSelected(dir + "/navtech_8bins_flag", 4 | 3, navtechPng(6, 8));
  writeSelected(dir + "/navtech_8bins_crc", 0x80 | 3, navtechPng(6, 8));
  writeSelected(dir + "/rgb", 3, encodePng(cv::Mat(3, 20, CV_8UC3, cv::Scalar(1, 2, 3))));
  writeSelected(dir + "/gray16", 3, encodePng(cv::Mat(3, 20, CV_16UC1, cv::Scalar(300))));
  writeDictionary("fuzz_navtech_png",
                  {std::string("\x89PNG\r\n\x1a\n", 8), "IHDR", "IDAT", "IEND", "PLTE", "tRNS"});
}

void navtechPixelSeeds() {
  const std::string dir = folder("fuzz_navtech_pixels");
  // Row metadata as the datasets have it: int64 time, uint16 encoder, flag, then a few bins.
  const auto rows = [](int count, int extra, std::int64_t t0, int step_us) {
    std::string bytes;
    for (int a = 0; a < count; ++a) {
      const std::int64_t t = t0 + std::int64_t(step_us) * a;
      for (int i = 0; i < 8; ++i)
        bytes += static_cast<char>((static_cast<std::uint64_t>(t) >> (8 * i)) & 0xff);
      const int encoder = 14 * a % cfear::kNavtechEncoderCountsPerTurn;
      bytes += static_cast<char>(encoder & 0xff);
      bytes += static_cast<char>(encoder >> 8);
      bytes += static_cast<char>(0xff);
      for (int b = 0; b < extra; ++b) bytes += static_cast<char>(a + 3 * b);
    }
    return bytes;
  };
  const std::string header = {0, 5, 0};  // 16 bytes per row given
  for (const int mode : {0, 1, 2}) {
    std::string h = header;
    h[0] = static_cast<char>(mode);
    writeFile(dir + "/mode" + std::to_string(mode), h + rows(8, 5, 1547131046353776, 625));
  }
  writeFile(dir + "/small", std::string{3, 8, 7} + rows(16, 8, 1733239501859565, 625));
  writeFile(dir + "/small_flag", std::string{7, 8, 7} + rows(16, 8, 1733239501859565, 625));
}

void groundTruthSeeds() {
  const std::string dir = folder("fuzz_ground_truth_csv");
  writeFile(dir + "/oxford",
            "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
            "destination_radar_timestamp\n"
            "1547131014730417,1547131014477724,0.000269,-0.000270,-0.000000,-0.000000,-0.000000,"
            "0.000011,1547131014603839,1547131014351772\n"
            "1547131014982113,1547131014730417,1.25,0.01,0,0,0,0.002,1547131014855838,"
            "1547131014603839\n");
  writeFile(dir + "/boreas",
            "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,"
            "angvel_z,angvel_y,angvel_x\n"
            "1630597331060160,623422.85,4848820.46,153.97,-0.0002,0.0002,0.00007,3.12624,0.03186,"
            "0.25671,0.0013,-0.0057,0.0011\n"
            "1630597331310160,623423.85,4848820.96,153.98,0.1,0.1,0,3.12624,0.03186,0.26,0,0,0\n");
  writeFile(dir + "/mulran",
            "1564718976161407002,1,0,0,353.7,0,1,0,120.5,0,0,1,19.9\n"
            "1564718976171407002,0.9999,-0.0141,0,353.9,0.0141,0.9999,0,120.6,0,0,1,19.9\n"
            "1564718976181407002,0.9998,-0.0200,0,354.2,0.0200,0.9998,0,120.8,0,0,1,19.9\n");
  writeDictionary("fuzz_ground_truth_csv",
                  {"source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw",
                   "GPSTime,easting,northing,altitude", ",", "e+308", "e-320",
                   "9223372036854775807", "-9223372036854775808", "nan", "inf", "0x"});
}

void mulranRaySeeds() {
  const std::string dir = folder("fuzz_mulran_ray_csv");
  const auto line = [](std::int64_t t_ns, int encoder) {
    std::string s = std::to_string(t_ns) + "," + std::to_string(encoder * 360.0 / 5600) + "," +
                    std::to_string(encoder) + "," + std::to_string(encoder / 14);
    for (int b = 0; b < cfear::kMulranBins; ++b) s += "," + std::to_string(b % 97 == 0 ? 80 : 0);
    return s + "\n";
  };
  std::string two, full;
  for (int a = 0; a < cfear::kMulranAzimuths; ++a) {
    const std::string l = line(1564718975911407002 + 625000LL * a, 14 * (a + 1));
    if (a < 2) two += l;
    full += l;
  }
  writeFile(dir + "/two_lines", two);
  writeFile(dir + "/full_scan", full);
  writeDictionary("fuzz_mulran_ray_csv",
                  {",", ",0", ",255", ",5600", "9223372036854775807", "-9223372036854775808"});
}

void scanReportSeeds() {
  const std::string dir = folder("fuzz_scan_report_csv");
  const std::string path = dir + "/scans.csv";
  cfear::ScanReportCsvWriter writer(path);
  std::set<std::string> tokens{",", "-1", "1e308", "nan", "2147483648", "9223372036854775807"};
  const cfear::StopReason reasons[] = {
      cfear::StopReason::kNotRun,         cfear::StopReason::kConverged,
      cfear::StopReason::kIterationLimit, cfear::StopReason::kTooFewCorrespondences,
      cfear::StopReason::kDegenerate,     cfear::StopReason::kInvalidInput};
  for (int i = 0; i < 6; ++i) {
    cfear::ScanReport r;
    r.timestamp_us = 1547131046480285 + 250000LL * i;
    r.pose = {1.25 * i, -0.01 * i, 0.002 * i};
    r.points = 1000 + i;
    r.features = 300 + i;
    r.filter_ms = 0.3;
    r.compensation_ms = 0.05;
    r.features_ms = 0.29;
    r.registration_ms = 1.38;
    r.outer_iterations = 3 + i;
    r.inner_iterations = 12 + i;
    r.correspondences = 250 + i;
    r.reason = reasons[i];
    r.fallback = i == 4;
    r.keyframe = i % 2 == 0;
    writer.write(r);
    tokens.insert(cfear::stopReasonName(r.reason));
  }
  writer.commit();
  // The header names every column: they go into the dictionary (mutations reorder them).
  const std::string csv = readFile(path);
  std::stringstream header(csv.substr(0, csv.find('\n')));
  for (std::string column; std::getline(header, column, ',');) tokens.insert(column);
  writeDictionary("fuzz_scan_report_csv", tokens);
}

void trajectorySeeds(const std::string& kitti_file) {
  const std::string dir = folder("fuzz_trajectory_io");
  cfear::Trajectory synthetic;
  for (int i = 0; i < 5; ++i)
    synthetic.push_back({1606417097528151 + 250000LL * i,
                         cfear::Se2{1.5 * i, 0.1 * i * i, 0.05 * i - 0.1}.matrix()});
  std::vector<std::pair<std::string, cfear::Trajectory>> sets{{"synthetic", synthetic}};
  if (!kitti_file.empty()) {
    cfear::Trajectory real = cfear::readTrajectory(kitti_file, cfear::TrajectoryFormat::kKitti);
    real.resize(std::min<std::size_t>(real.size(), 20));
    for (std::size_t i = 0; i < real.size(); ++i)
      real[i].timestamp_us = synthetic[0].timestamp_us + 250000LL * i;
    sets.push_back({"real", real});
  }
  for (const auto& [name, trajectory] : sets)
    for (const auto format : {cfear::TrajectoryFormat::kKitti, cfear::TrajectoryFormat::kTum,
                              cfear::TrajectoryFormat::kBoreas})
      cfear::writeTrajectory(dir + "/" + name + "_" + cfear::trajectoryFormatName(format),
                             trajectory, format);
  writeDictionary("fuzz_trajectory_io",
                  {"# ", " ", "\t", "\r", "e+308", "e-320", "-0", "1e-3", "0x1p-1074",
                   "9223372036854775807", "9007199254740993", "nan", "inf"});
}

void configSeeds() {
  const std::string dir = folder("fuzz_config_text");
  // Values of every kind of key, and numbers at the edges of what strtod reads (a hex float
  // names a subnormal exactly, which the decimal that configToText prints does not).
  std::set<std::string> tokens{" = ", "true",    "false",     "on",        "off",   "1",
                               "0",   "#",       "\n",        "keyframes", "p2p",   "p2l",
                               "p2d", "none",    "huber",     "cauchy",    "1e308", "-0",
                               "nan", "1000000", "0x1p-1074", "e-310"};
  for (const auto& key : cfear::configKeys()) tokens.insert(key);
  int n = 0;
  for (const auto& preset : cfear::presetNames()) {
    tokens.insert(preset);
    for (const auto dataset :
         {cfear::DatasetKind::kOxford, cfear::DatasetKind::kBoreas, cfear::DatasetKind::kMulran})
      writeFile(dir + "/preset" + std::to_string(n++),
                cfear::configToText(cfear::presetConfig(preset, dataset)));
  }
  writeFile(dir + "/edits",
            "# a hand-written --config file\n  k = 12  \nkeyframes=4\n\n"
            "z_min = 65 # comment\r\ncost = p2l\nloss=huber\n");
  writeDictionary("fuzz_config_text", tokens);
}

void pcdSeeds() {
  const std::string dir = folder("fuzz_pcd_file");
  std::vector<cfear::SurfaceFeature> features(3);
  features[1].mean = {1.5, -2.0};
  cfear::SurfacePcdStream map(dir + "/keyframe_map.pcd");
  map.append(features);
  map.close();
  writeFile(dir + "/ascii.pcd",
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
            "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
            "1 2 0 60\n3 4 0 61\n");
  writeDictionary("fuzz_pcd_file", {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
                                    "VIEWPOINT", "POINTS", "DATA", "ascii", "binary",
                                    "binary_compressed", "F", "U", "I", "18446744073709551615"});
}

void studySeeds() {
  const std::string dir = folder("fuzz_study_file");
  writeFile(dir + "/grid.yaml",
            "study: grid\nmax_scans: 50\nsettings_per_task: 4\nsequences:\n  - dataset: sim\n"
            "    take: [sim:urban:500, sim:highway:800]\n    seeds: [7, 9]\n"
            "presets: [cfear-3-p2d, cfear-3]\ngrid:\n  max_keyframes: [1, 4]\n"
            "  k: {from: 8, to: 16, step: 4}\n");
  writeFile(
      dir + "/output.yaml",
      "study: o\noutput: \"out dir/x\"\nsequences:\n  - dataset: sim\n    take: sim:motorway\n"
      "grid:\n  keyframe_distance_m: {from: 0.5, to: 2.5, step: 0.5}\n");
  writeDictionary("fuzz_study_file", {"study: ",   "output: ", "sequences:", "  - dataset: ",
                                      "sim",       "oxford",   "take: ",     "seeds: ",
                                      "presets: ", "grid:",    "{from: ",    ", to: ",
                                      ", step: ",  "[",        "]",          "\\n",
                                      "%",         "'",        "\"",         "$(",
                                      "`",         ";",        "..",         "/",
                                      "1e308",     "cfear-3",  "max_scans: "});
}

// The harness's byte layout (fuzz_polar_scan.cpp): a regular sweep of 16 x 32 bins.
void polarScanSeeds() {
  const std::string dir = folder("fuzz_polar_scan");
  std::string bytes;
  const auto put = [&](const auto v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(std::uint8_t{16});
  put(std::uint8_t{32});
  put(0.5);                                  // range resolution
  put(-0.31);                                // range offset
  put(std::int64_t{1'547'131'046'004'688});  // mid-sweep of the stamps below
  put(std::uint8_t{1});                      // regular
  put(std::int64_t{1'547'131'046'000'000});
  put(std::int32_t{625});
  put(0.1);
  for (int i = 0; i < 16 * 32; ++i) bytes.push_back(static_cast<char>((i * 37) % 256));
  put(std::uint8_t{12});
  put(std::uint8_t{60});
  put(std::uint8_t{25});
  writeFile(dir + "/sweep", bytes);
}

// A small scan image and a ground-truth pose, in both wire formats (selector: bit 0 the wire,
// bit 1 the message).
void cdrSeeds() {
  const std::string dir = folder("fuzz_cdr");
  cfear::PolarScan scan;
  scan.num_azimuths = 8;
  scan.num_bins = 4;
  for (int a = 0; a < 8; ++a) {
    scan.azimuth_rad.push_back(cfear::kTwoPi * (700 * a + 13) / 5600);
    scan.azimuth_time_us.push_back(1'547'131'046'000'000 + 31'250 * a);
    scan.valid.push_back(1);
    for (int b = 0; b < 4; ++b) scan.intensity.push_back(static_cast<std::uint8_t>(a * 4 + b));
  }
  scan.timestamp_us = cfear::midSweepTimestamp(scan.azimuth_time_us);
  scan.range_resolution_m = 0.0438;
  const cfear::ImageMessage image = cfear::imageFromPolarScan(scan);
  cfear::StampedPose pose{scan.timestamp_us, cfear::poseFromXyzRpy(1, 2, 3, 0.1, 0.2, 0.3)};
  const cfear::OdometryMessage odometry = cfear::odometryFromPose(pose, "world", "navtech");
  for (int wire = 0; wire < 2; ++wire) {
    const auto w = wire ? cfear::detail::Wire::kRos1 : cfear::detail::Wire::kCdr;
    const auto i = cfear::detail::encodeImage(image, w, "seed");
    const auto o = cfear::detail::encodeOdometry(odometry, w, "seed");
    const std::string tag = wire ? "ros1" : "cdr";
    writeSelected(dir + "/image_" + tag, static_cast<std::uint8_t>(wire),
                  std::string(i.begin(), i.end()));
    writeSelected(dir + "/odometry_" + tag, static_cast<std::uint8_t>(2 | wire),
                  std::string(o.begin(), o.end()));
  }
  writeDictionary("fuzz_cdr", {"mono8", "8UC1", "navtech", std::string("\x00\x01\x00\x00", 4),
                               std::string("\x00\x00\x00\x00", 4)});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: cfear_fuzz_seeds OUT_DIR [KITTI_FILE]\n";
    return 2;
  }
  out_dir = argv[1];
  mkdir(out_dir.c_str(), 0755);
  try {
    navtechPngSeeds();
    navtechPixelSeeds();
    groundTruthSeeds();
    mulranRaySeeds();
    scanReportSeeds();
    trajectorySeeds(argc == 3 ? argv[2] : "");
    configSeeds();
    pcdSeeds();
    studySeeds();
    polarScanSeeds();
    cdrSeeds();
  } catch (const cfear::Error& e) {
    std::cerr << "cfear_fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
