// Runs CFEAR radar odometry through the installed cfear::core alone: on 40 scans of a
// simulated drive (and on the real Oxford scans, if a data folder is given), and checks that
// the trajectory follows the ground truth.
#include <cfear/datasets/scan_sequence.h>
#include <cfear/odometry/radar_odometry.h>
#include <cfear/sim/simulated_sequence.h>
#include <cfear/version.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#if __has_include(<pcl/point_cloud.h>)
#error "PCL's headers reached a cfear::core consumer"
#endif

namespace {

// Position error at the last scan, metres.
double finalError(const cfear::ScanSequence& sequence, std::size_t scans) {
  cfear::RadarOdometry odometry(cfear::presetConfig("cfear-ctf-s10", sequence.kind()));
  for (std::size_t i = 0; i < scans; ++i) odometry.process(sequence.read(i));
  const auto est = cfear::Se2::fromMatrix(odometry.trajectory().back().pose);
  const auto gt = cfear::Se2::fromMatrix((*sequence.groundTruth())[scans - 1].pose);
  std::printf("%zu scans: at (%.2f, %.2f), ground truth (%.2f, %.2f)\n", scans, est.x_m, est.y_m,
              gt.x_m, gt.y_m);
  return std::hypot(est.x_m - gt.x_m, est.y_m - gt.y_m);
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("cfear %s\n", cfear::versionString());
  cfear::sim::SimulationParams params;
  params.length_m = 150;
  params.max_scans = 40;
  const cfear::sim::SimulatedSequence simulated(params);
  if (!(finalError(simulated, simulated.size()) < 0.5)) return 1;
  if (argc > 1 && std::filesystem::exists(std::string(argv[1]) + "/oxford_tiny")) {
    const auto real = cfear::openScanSequence(std::string(argv[1]) + "/oxford_tiny");
    if (!(finalError(*real, real->size()) < 0.5)) return 1;  // 19.4 m driven
  }
  return 0;
}
