// cfear_realism: puts a simulated scan beside a real one. Prints a markdown table of the
// filtered points (k = 12, z_min = 60) of both, and writes both as Cartesian images, so
// the README's realism figures can be regenerated:
//   cfear_realism ../shared/data/oxford_tiny docs/
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/error.h"
#include "cfear/features/k_strongest.h"
#include "cfear/io/cartesian_image.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"

namespace {

struct ScanStats {
  double scans = 0, kept = 0, zeros = 0, bins = 0, intensity_sum = 0;
  double hist[6] = {0};  // kept intensity [60,75) [75,90) [90,105) [105,120) [120,135) >=135
  double near20 = 0;     // kept points within 20 m

  void add(const cfear::PolarScan& scan) {
    ++scans;
    for (auto v : scan.intensity) zeros += v == 0;
    bins += scan.intensity.size();
    for (const auto& kb : cfear::kStrongestBins(scan, {})) {
      const int v = scan.row(kb.azimuth)[kb.bin];
      ++kept;
      intensity_sum += v;
      ++hist[std::min(5, (v - 60) / 15)];
      near20 += scan.binRange_m(kb.bin) < 20.0;
    }
  }
};

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, {"--scans", "--scene", "--seed"}, {"--help"});
  if (args.has("--help") || args.positional().size() != 2) {
    std::cout << "usage: cfear_realism <real Oxford dataset folder> <output folder> [--scans 11] "
                 "[--scene urban]\n";
    return args.has("--help") ? 0 : 1;
  }
  const auto real = cfear::openScanSequence(args.positional()[0]);
  const std::size_t n = std::min<std::size_t>(args.integer("--scans", 11), real->size());
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::sceneFromName(args.text("--scene", "urban"));
  params.length_m = 400;
  params.seed = static_cast<std::uint32_t>(args.integer("--seed", 7));
  const cfear::sim::SimulatedSequence sim(params);
  ScanStats r, s;
  for (std::size_t i = 0; i < n; ++i) {
    r.add(real->read(i));
    s.add(sim.read(20 + i * 4));
  }
  const std::filesystem::path out(args.positional()[1]);
  std::filesystem::create_directories(out);
  cfear::writeCartesianImage(real->read(0), (out / "real_oxford_scan.jpg").string());
  cfear::writeCartesianImage(sim.read(40), (out / "simulated_oxford_scan.jpg").string());
  auto row = [](const char* label, double a, double b, const char* fmt) {
    std::printf("| %s | ", label);
    std::printf(fmt, a);
    std::printf(" | ");
    std::printf(fmt, b);
    std::printf(" |\n");
  };
  std::printf(
      "| k = 12, z_min = 60, %zu scans each | real Oxford | simulated %s |\n| --- | --- | --- |\n",
      n, cfear::sim::sceneName(params.scene).c_str());
  row("filtered points per scan", r.kept / r.scans, s.kept / s.scans, "%.0f");
  row("mean intensity of filtered points", r.intensity_sum / r.kept, s.intensity_sum / s.kept,
      "%.1f");
  row("filtered points within 20 m", 100 * r.near20 / r.kept, 100 * s.near20 / s.kept, "%.0f %%");
  row("bins reading 0", 100 * r.zeros / r.bins, 100 * s.zeros / s.bins, "%.1f %%");
  const char* labels[] = {"intensity 60-74",   "intensity 75-89",   "intensity 90-104",
                          "intensity 105-119", "intensity 120-134", "intensity >= 135"};
  for (int i = 0; i < 6; ++i)
    row(labels[i], 100 * r.hist[i] / r.kept, 100 * s.hist[i] / s.kept, "%.1f %%");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_realism", run, argc, argv); }
