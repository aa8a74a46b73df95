// The PCL drop-in, as the README's quick start (b) shows it: where an ICP or NDT pipeline
// registers a scan to the previous one, only the registration's type changes. Registers two
// PCD scans (as cfear_convert writes them) and prints the scan's motion in the previous scan's
// frame. The README quotes the lines from the include of the registration to the final
// transformation; tests/docs/test_readme.py checks that it quotes them word for word.
// Usage: example_pcl_drop_in <previous_scan.pcd> <scan.pcd>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>

#include "cfear/angles.h"
#include "cfear/pcl/point_to_distribution_registration.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <previous_scan.pcd> <scan.pcd>\n", argv[0]);
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZI>::Ptr previous_scan(new pcl::PointCloud<pcl::PointXYZI>),
      scan(new pcl::PointCloud<pcl::PointXYZI>);
  for (int i = 1; i <= 2; ++i) {
    if (pcl::io::loadPCDFile(argv[i], i == 1 ? *previous_scan : *scan) != 0) {
      std::fprintf(stderr, "%s: cannot read PCD file\n", argv[i]);
      return 1;
    }
  }
  const Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();

  // was: pcl::IterativeClosestPoint<pcl::PointXYZI, pcl::PointXYZI> reg;
  //  or: pcl::NormalDistributionsTransform<pcl::PointXYZI, pcl::PointXYZI> reg;
  cfear::PointToDistributionRegistration<pcl::PointXYZI, pcl::PointXYZI> reg;
  reg.setInputSource(scan);
  reg.setInputTarget(previous_scan);
  reg.setMaximumIterations(8);            // pcl::Registration's settings apply
  reg.setMaxCorrespondenceDistance(2.0);  // metres
  pcl::PointCloud<pcl::PointXYZI> aligned;
  reg.align(aligned, guess);
  const bool converged = reg.hasConverged();  // if not, reg.getStopReason() says why
  const Eigen::Matrix4f motion = reg.getFinalTransformation();  // scan in previous_scan's frame

  const double yaw_deg = std::atan2(motion(1, 0), motion(0, 0)) * 180.0 / cfear::kPi;
  std::printf("%s: x %.3f m, y %.3f m, yaw %.3f deg\n",
              cfear::stopReasonName(reg.getStopReason()).c_str(), motion(0, 3), motion(1, 3),
              yaw_deg);
  return converged ? 0 : 1;
}
