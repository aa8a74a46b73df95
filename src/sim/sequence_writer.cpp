#include "cfear/sim/sequence_writer.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "cfear/datasets/navtech_png.h"
#include "cfear/error.h"
#include "cfear/io/atomic_file.h"

namespace cfear::sim {

namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void makeFolder(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::create_directories(p, ec);
  if (ec) throw Error(p.string(), "cannot create folder (" + ec.message() + ")");
}

void writeMulranPng(const PolarScan& scan, const std::string& path) {
  cv::Mat image(scan.num_bins, scan.num_azimuths, CV_8UC1);  // range rows x azimuth columns
  for (int a = 0; a < scan.num_azimuths; ++a)
    for (int b = 0; b < scan.num_bins; ++b) image.at<std::uint8_t>(b, a) = scan.row(a)[b];
  AtomicFile file(path);
  if (!cv::imwrite(file.tempPath(), image)) throw Error(path, "cannot write PNG");
  file.commit();
}

}  // namespace

void writeSimulatedSequence(const SimulatedSequence& seq, const std::string& folder,
                            const std::function<void(std::size_t)>& on_scan_written) {
  namespace fs = std::filesystem;
  const fs::path root(folder);
  const Trajectory& gt = *seq.groundTruth();
  const RadarSimulator& sim = seq.simulator();
  const DatasetKind format = seq.kind();
  const fs::path scans =
      format == DatasetKind::kMulran ? root / "sensor_data" / "radar" / "polar" : root / "radar";
  makeFolder(scans);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const PolarScan scan = seq.read(i);
    const std::string path = (scans / (scan.name + ".png")).string();
    if (format == DatasetKind::kMulran)
      writeMulranPng(scan, path);
    else
      encodeNavtechPng(scan, path);
    if (on_scan_written) on_scan_written(i + 1);
  }
  switch (format) {
    case DatasetKind::kOxford: {
      writeTextFileAtomically((root / "radar.timestamps").string(), [&](std::ostream& out) {
        for (std::size_t i = 0; i < seq.size(); ++i) out << seq.entry(i).name << " 1\n";
      });
      makeFolder(root / "gt");
      writeTextFileAtomically((root / "gt" / "radar_odometry.csv").string(), [&](std::ostream&
                                                                                     out) {
        out << "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
               "destination_radar_timestamp\n";
        for (std::size_t i = 1; i < seq.size(); ++i) {
          const Se2 rel = Se2::fromMatrix(rigidInverse(gt[i - 1].pose) * gt[i].pose);
          out << gt[i].timestamp_us << ',' << gt[i - 1].timestamp_us << ',' << num(rel.x_m) << ','
              << num(rel.y_m) << ",0,0,0," << num(rel.yaw_rad) << ',' << seq.entry(i).name << ','
              << seq.entry(i - 1).name << '\n';
        }
      });
      break;
    }
    case DatasetKind::kBoreas: {
      makeFolder(root / "applanix");
      writeTextFileAtomically(
          (root / "applanix" / "radar_poses.csv").string(), [&](std::ostream& out) {
            out << "GPSTime,easting,northing,altitude,vel_east,vel_north,vel_up,roll,pitch,heading,"
                   "angvel_z,angvel_y,angvel_x\n";
            constexpr double kEasting0 = 620000.0, kNorthing0 = 4840000.0;  // a UTM-like origin
            for (std::size_t i = 0; i < seq.size(); ++i) {
              const std::int64_t t =
                  seq.entry(i).name_stamp_us;  // Boreas poses are at the file stamp
              const Se2 p = sim.poseAt(t), q = sim.poseAt(t + 10000);
              const double vx = (q.x_m - p.x_m) / 0.01, vy = (q.y_m - p.y_m) / 0.01,
                           wz = (q.yaw_rad - p.yaw_rad) / 0.01;
              out << t << ',' << num(kEasting0 + p.x_m) << ',' << num(kNorthing0 + p.y_m) << ",150,"
                  << num(vx) << ',' << num(vy) << ",0,0,0," << num(-p.yaw_rad) << ',' << num(wz)
                  << ",0,0\n";
            }
          });
      break;
    }
    case DatasetKind::kMulran: {
      writeTextFileAtomically((root / "global_pose.csv").string(), [&](std::ostream& out) {
        for (std::size_t i = 0; i < seq.size(); ++i) {
          const Eigen::Matrix4d& T = gt[i].pose;
          out << gt[i].timestamp_us << "000";
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) out << ',' << num(T(r, c));
          out << '\n';
        }
      });
      break;
    }
    case DatasetKind::kRadiate:  // no simulated sensor records in this layout
    case DatasetKind::kBag:
    case DatasetKind::kAuto:
      break;
  }
}

}  // namespace cfear::sim
