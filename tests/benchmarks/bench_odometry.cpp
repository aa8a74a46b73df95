// Time per scan of the whole odometry pipeline (filter, motion compensation, surface points,
// registration, keyframe update; PNG decoding excluded), single thread, Oxford-size scans,
// with the keyframe FIFO full: cfear-3-p2d and cfear-ctf-s10 on a simulated urban drive (the
// scans are rendered before timing). Besides Google Benchmark's time (the mean of process()
// per scan), each run reports the median and the p99 over its scans, of the whole call and
// of every stage (the stage times the odometry reports, ScanReport), as counters:
//   build/tests/benchmarks/bench_odometry --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// p99 is the nearest rank over every timed scan of a run (thousands), so one preempted scan
// does not decide it; a busy machine still shows in it.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "cfear/eval/statistics.h"
#include "cfear/odometry/radar_odometry.h"
#include "cfear/sim/simulated_sequence.h"

namespace {

const std::vector<cfear::PolarScan>& simulatedScans() {
  static const std::vector<cfear::PolarScan> scans = [] {
    cfear::sim::SimulationParams p;
    p.length_m = 600;
    const cfear::sim::SimulatedSequence sim(p);
    std::vector<cfear::PolarScan> s;
    for (std::size_t i = 0; i < std::min<std::size_t>(sim.size(), 300); ++i)
      s.push_back(sim.read(i));
    return s;
  }();
  return scans;
}

struct StageTimes {
  std::vector<double> total, filter, compensation, features, registration, keyframe;
  void add(const cfear::ScanReport& r, double total_ms) {
    total.push_back(total_ms);
    filter.push_back(r.filter_ms);
    compensation.push_back(r.compensation_ms);
    features.push_back(r.features_ms);
    registration.push_back(r.registration_ms);
    keyframe.push_back(r.keyframe_ms);
  }
  void report(benchmark::State& state) const {
    const auto put = [&](const char* name, const std::vector<double>& v) {
      state.counters[std::string(name) + "_p50"] = cfear::medianOf(v);
      state.counters[std::string(name) + "_p99"] = cfear::percentileOf(v, 99);
    };
    put("ms", total);
    put("filter", filter);
    put("comp", compensation);
    put("feat", features);
    put("reg", registration);
    put("kf", keyframe);
  }
};

void BM_OdometryPerScan(benchmark::State& state, const char* preset) {
  const auto& scans = simulatedScans();
  const std::size_t warmup = 40;  // enough driving to fill the keyframe FIFO
  std::unique_ptr<cfear::RadarOdometry> odo;
  std::size_t i = scans.size();
  StageTimes times;
  for (auto _ : state) {
    if (i == scans.size()) {  // start over (untimed) with a full FIFO
      odo = std::make_unique<cfear::RadarOdometry>(cfear::presetConfig(preset));
      for (i = 0; i < warmup; ++i) odo->process(scans[i]);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const cfear::ScanReport r = odo->process(scans[i++]);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(s);
    times.add(r, 1e3 * s);
    benchmark::DoNotOptimize(r);
  }
  times.report(state);
}

}  // namespace

BENCHMARK_CAPTURE(BM_OdometryPerScan, cfear_3_p2d, "cfear-3-p2d")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OdometryPerScan, cfear_ctf_s10, "cfear-ctf-s10")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
