// Median time to simulate one Oxford-preset scan (400 azimuths x 3768 bins) in memory,
// for each scene, and along the real 9 km Oxford motion profile. Single thread. Run:
//   build/tests/benchmarks/bench_simulator --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "cfear/sim/simulated_sequence.h"

namespace {

void BM_SimulateScan(benchmark::State& state, cfear::sim::Scene scene) {
  cfear::sim::SimulationParams params;
  params.scene = scene;
  params.length_m = 2000;
  const cfear::sim::SimulatedSequence sim(params);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.read(k));
    k = (k + 37) % sim.size();  // scans from all over the drive
  }
}

void BM_SimulateScanAlongRealOxfordDrive(benchmark::State& state) {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  const std::string csv = std::string(env && *env ? env : CFEAR_SHARED_DATA_DIR) +
                          "/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv";
  if (!std::filesystem::exists(csv)) {
    state.SkipWithError(("real motion profile not found: " + csv).c_str());
    return;
  }
  cfear::sim::SimulationParams params;
  params.trajectory_file = csv;
  const cfear::sim::SimulatedSequence sim(params);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.read(k));
    k = (k + 101) % sim.size();
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_SimulateScan, urban, cfear::sim::Scene::kUrban)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateScan, suburban, cfear::sim::Scene::kSuburban)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateScan, highway, cfear::sim::Scene::kHighway)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateScan, forest, cfear::sim::Scene::kForest)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateScan, corridor, cfear::sim::Scene::kCorridor)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateScanAlongRealOxfordDrive)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
