// Median time to simulate one Oxford-preset scan (400 azimuths x 3768 bins) in memory,
// for each scene, along the real 9 km Oxford motion profile and along a real Boreas route.
// Single thread. Run:
//   build/tests/benchmarks/bench_simulator --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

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

// One scan rendered along a real route file (cfear/sim/route_profile.h) of ../shared/data.
void simulateAlongRoute(benchmark::State& state, const std::string& relative_path) {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  const std::string route =
      std::string(env && *env ? env : CFEAR_SHARED_DATA_DIR) + "/" + relative_path;
  if (!std::filesystem::exists(route)) {
    state.SkipWithError(("real route not found: " + route).c_str());
    return;
  }
  cfear::sim::SimulationParams params;
  params.trajectory_file = route;
  const cfear::sim::SimulatedSequence sim(params);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.read(k));
    k = (k + 101) % sim.size();
  }
}

void BM_SimulateScanAlongRealOxfordDrive(benchmark::State& state) {
  simulateAlongRoute(state, "oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv");
}

// Boreas' radar poses of boreas-2021-09-02-11-42 (4134 frames).
void BM_SimulateScanAlongRealBoreasDrive(benchmark::State& state) {
  simulateAlongRoute(state, "boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv");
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
BENCHMARK(BM_SimulateScanAlongRealBoreasDrive)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
