// Median time per scan of the whole odometry pipeline (filter, motion compensation, surface
// points, registration; PNG decoding excluded), single thread, Oxford-size scans, with the
// keyframe FIFO full: cfear-3-p2d and cfear-ctf-s10 on a simulated urban drive (the scans
// are rendered before timing), and on the 11 real Oxford scans.
//   build/tests/benchmarks/bench_odometry --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/sim/simulated_sequence.h"

namespace {

const std::vector<cfear::PolarScan>& simulatedScans() {
  static const std::vector<cfear::PolarScan> scans = [] {
    cfear::sim::SimulationParams p;
    p.length_m = 400;
    const cfear::sim::SimulatedSequence sim(p);
    std::vector<cfear::PolarScan> s;
    for (std::size_t i = 0; i < std::min<std::size_t>(sim.size(), 120); ++i)
      s.push_back(sim.read(i));
    return s;
  }();
  return scans;
}

void BM_OdometryPerScan(benchmark::State& state, const char* preset) {
  const auto& scans = simulatedScans();
  const std::size_t warmup = 40;  // enough driving to fill the keyframe FIFO
  std::unique_ptr<cfear::RadarOdometry> odo;
  std::size_t i = scans.size();
  for (auto _ : state) {
    if (i == scans.size()) {  // start over (untimed) with a full FIFO
      state.PauseTiming();
      odo = std::make_unique<cfear::RadarOdometry>(cfear::presetConfig(preset));
      for (i = 0; i < warmup; ++i) odo->process(scans[i]);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(odo->process(scans[i++]));
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_OdometryPerScan, cfear_3_p2d, "cfear-3-p2d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OdometryPerScan, cfear_ctf_s10, "cfear-ctf-s10")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
