// cfear_realism: puts a simulated scan beside a real one. Prints a markdown table of the
// filtered points (k = 12, z_min = 60) of both, and writes both as Cartesian images, so
// the realism figures of docs/simulator.md can be regenerated:
//   cfear_realism ../shared/data/oxford_tiny docs/
#include <cstdio>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/io/cartesian_image.h"
#include "cfear/sim/realism_stats.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"

namespace {

const char* kUsage =
    "usage: cfear_realism <real Oxford dataset folder> <output folder> [--scans 11] "
    "[--scene urban] [--seed 7]\n"
    "  --scene: urban, suburban, highway, forest, corridor or motorway\n";

void row(const char* label, double real, double simulated, const char* format) {
  std::printf("| %s | ", label);
  std::printf(format, real);
  std::printf(" | ");
  std::printf(format, simulated);
  std::printf(" |\n");
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage, {"--scans", "--scene", "--seed"}, {});
  if (args.helpShown()) return 0;
  if (args.positional().size() != 2)
    throw cfear::Error("", "expected a real Oxford folder and an output folder (see --help)");
  const auto real = cfear::openScanSequence(args.positional()[0]);
  const std::size_t n = std::min<std::size_t>(args.integer("--scans", 11), real->size());
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::sceneFromName(args.text("--scene", "urban"));
  params.length_m = 400;
  params.seed = args.seed();
  const cfear::sim::SimulatedSequence sim(params);
  cfear::sim::ScanStatistics r, s;
  for (std::size_t i = 0; i < n; ++i) {
    r.add(real->read(i));
    s.add(sim.read(20 + i * 4));
  }
  const std::filesystem::path out(args.positional()[1]);
  std::filesystem::create_directories(out);
  cfear::writeCartesianImage(real->read(0), (out / "real_oxford_scan.jpg").string());
  cfear::writeCartesianImage(sim.read(40), (out / "simulated_oxford_scan.jpg").string());
  std::printf(
      "| k = 12, z_min = 60, %zu scans each | real Oxford | simulated %s |\n"
      "| --- | --- | --- |\n",
      n, cfear::sim::sceneName(params.scene).c_str());
  row("filtered points per scan", r.keptPerScan(), s.keptPerScan(), "%.0f");
  row("mean intensity of filtered points", r.meanIntensity(), s.meanIntensity(), "%.1f");
  row("filtered points within 20 m", r.percentWithin20m(), s.percentWithin20m(), "%.0f %%");
  row("bins reading 0", r.percentZeroBins(), s.percentZeroBins(), "%.1f %%");
  const char* labels[] = {"intensity 60-74",   "intensity 75-89",   "intensity 90-104",
                          "intensity 105-119", "intensity 120-134", "intensity >= 135"};
  for (int i = 0; i < 6; ++i) row(labels[i], r.percentInBand(i), s.percentInBand(i), "%.1f %%");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_realism", run, argc, argv); }
