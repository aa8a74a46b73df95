#include "cfear/pcl/pcd_io.h"

#include <pcl/io/pcd_io.h>

#include <fstream>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/pcl/surface_cloud.h"

namespace cfear {

namespace {

// PCL's ASCII writer returns success when the disk is full (its stream is never checked), so
// a written file is checked against what it must hold: the header's point count, then for
// binary data exactly POINTS x (the fields' bytes), for ASCII one complete line per point.
void verifyPcdFile(const std::string& written, const std::string& path, std::size_t points) {
  std::ifstream in(written, std::ios::binary);
  std::string line, data;
  std::size_t point_bytes = 0, header_points = 0;
  std::vector<std::size_t> sizes, counts;
  while (data.empty() && std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    std::size_t v = 0;
    if (key == "SIZE")
      while (fields >> v) sizes.push_back(v);
    else if (key == "COUNT")
      while (fields >> v) counts.push_back(v);
    else if (key == "POINTS")
      fields >> header_points;
    else if (key == "DATA")
      fields >> data;
  }
  if (data.empty() || header_points != points || sizes.size() != counts.size())
    throw Error(path, "PCD file incomplete after writing (disk full?)");
  for (std::size_t i = 0; i < sizes.size(); ++i) point_bytes += sizes[i] * counts[i];
  const std::streamoff header_bytes = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff body = in.tellg() - header_bytes;
  bool complete = false;
  if (data == "binary") {
    complete = body == static_cast<std::streamoff>(points * point_bytes);
  } else if (data == "ascii") {
    std::size_t lines = 0;
    char last = '\n';
    in.seekg(header_bytes);
    for (char c; in.get(c);) {
      lines += c == '\n';
      last = c;
    }
    complete = lines == points && last == '\n';
  }
  if (!complete)
    throw Error(path, "PCD file incomplete after writing (disk full?): " + std::to_string(body) +
                          " bytes of point data for " + std::to_string(points) + " points");
}

template <typename PointT>
void saveAtomically(const std::string& path, const pcl::PointCloud<PointT>& cloud,
                    PcdEncoding encoding) {
  AtomicFile file(path);
  pcl::PCDWriter writer;
  const int status =
      cloud.empty()
          // PCL refuses to write an empty cloud in binary; ASCII keeps a valid header.
          ? writer.writeASCII(file.tempPath(), cloud)
          : writer.write(file.tempPath(), cloud, encoding == PcdEncoding::kBinary);
  if (status != 0) throw Error(path, "cannot write PCD file");
  verifyPcdFile(file.tempPath(), path, cloud.size());
  file.commit();
}

}  // namespace

void savePcdAtomically(const std::string& path, const pcl::PointCloud<PointRadar>& cloud,
                       PcdEncoding encoding) {
  saveAtomically(path, cloud, encoding);
}

void loadPcd(const std::string& path, pcl::PointCloud<PointRadar>& cloud) {
  pcl::PCDReader reader;
  if (reader.read(path, cloud) != 0) throw Error(path, "cannot read PCD file");
}

void saveSurfacePcd(const std::string& path, const std::vector<SurfaceFeature>& features) {
  pcl::PointCloud<PointSurface> cloud;
  toPointCloud(features, cloud);
  saveAtomically(path, cloud, PcdEncoding::kBinary);
}

std::vector<SurfaceFeature> loadSurfacePcd(const std::string& path) {
  pcl::PointCloud<PointSurface> cloud;
  if (pcl::PCDReader().read(path, cloud) != 0) throw Error(path, "cannot read PCD file");
  return toSurfaceFeatures(cloud);
}

std::size_t writeScansAsPcd(const ScanSequence& sequence, std::size_t scans,
                            const std::filesystem::path& folder, const PcdConversion& conversion,
                            const std::function<void(std::size_t)>& after_scan) {
  RadarKStrongestFilter<PointRadar> filter;
  filter.setParams(conversion.filter);
  pcl::PointCloud<PointRadar> cloud;
  std::size_t points = 0;
  for (std::size_t i = 0; i < scans; ++i) {
    const PolarScan scan = sequence.read(i);
    if (conversion.dense)
      polarScanToCloud(scan, cloud);
    else
      filter.filterScan(scan, cloud);
    points += cloud.size();
    savePcdAtomically((folder / (scan.name + ".pcd")).string(), cloud, conversion.encoding);
    if (after_scan) after_scan(i);
  }
  if (sequence.groundTruth()) {
    const Trajectory gt(sequence.groundTruth()->begin(),
                        sequence.groundTruth()->begin() + static_cast<std::ptrdiff_t>(scans));
    writeTrajectory((folder / "ground_truth.tum").string(), gt, TrajectoryFormat::kTum);
    writeTrajectory((folder / "ground_truth_kitti.txt").string(), gt, TrajectoryFormat::kKitti);
  }
  return points;
}

}  // namespace cfear
