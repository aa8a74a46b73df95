#include "scans_to_pcd.h"

#include "cfear/io/run_files.h"
#include "cfear/io/trajectory_io.h"
#include "cfear/pcl/polar_cloud.h"
#include "cfear/pcl/radar_k_strongest.h"

namespace cfear {

std::string pcdFileStem(const ScanSequence& sequence, std::size_t i, const PolarScan& scan) {
  // A RADIATE file name is a frame number; its time is only in Navtech_Polar.txt (the entry's
  // stamp, floored to microseconds as Oxford's and Boreas' names are).
  if (sequence.kind() == DatasetKind::kRadiate)
    return std::to_string(sequence.entry(i).name_stamp_us);
  return scan.name;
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
    savePcdAtomically((folder / (pcdFileStem(sequence, i, scan) + ".pcd")).string(), cloud,
                      conversion.encoding);
    if (after_scan) after_scan(i);
  }
  if (sequence.groundTruth()) {
    const Trajectory gt(sequence.groundTruth()->begin(),
                        sequence.groundTruth()->begin() + static_cast<std::ptrdiff_t>(scans));
    writeTrajectory((folder / run_files::kGroundTruthTum).string(), gt, TrajectoryFormat::kTum);
    writeTrajectory((folder / run_files::kGroundTruthKitti).string(), gt, TrajectoryFormat::kKitti);
  }
  return points;
}

}  // namespace cfear
