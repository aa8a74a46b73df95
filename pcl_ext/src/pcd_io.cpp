#include "cfear/pcl/pcd_io.h"

#include <pcl/io/pcd_io.h>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/pcl/surface_cloud.h"

namespace cfear {

namespace {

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
