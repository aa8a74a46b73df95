// Median time of the k-strongest filter on a real Oxford scan (400 x 3768), with PNG
// decoding timed separately. Single thread. Run:
//   build/tests/benchmarks/bench_k_strongest --benchmark_repetitions=10
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "cfear/datasets/scan_files.h"
#include "cfear/features/k_strongest.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cli_args.h"

namespace {

std::string scanPath() {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  return std::string(env && *env ? env : CFEAR_SHARED_DATA_DIR) +
         "/oxford_tiny/radar/1547131046353776.png";
}

void BM_DecodeOxfordPng(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cfear::decodeOxfordScan(scanPath()));
}

// OpenCV's decoder alone, to show what the reader adds (chunk checks, metadata, copy).
void BM_OpenCvImreadOnly(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cv::imread(scanPath(), cv::IMREAD_UNCHANGED));
}

void BM_KStrongestBins(benchmark::State& state) {
  const auto scan = cfear::decodeOxfordScan(scanPath());
  for (auto _ : state) benchmark::DoNotOptimize(cfear::kStrongestBins(scan, {}));
}

// The odometry's entry point: kernel plus conversion to Cartesian points (the core's points).
void BM_KStrongestPoints(benchmark::State& state) {
  const auto scan = cfear::decodeOxfordScan(scanPath());
  cfear::RadarPoints points;
  for (auto _ : state) {
    cfear::kStrongestPoints(scan, {}, points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}

// The same through the PCL class, into a pcl::PointCloud<cfear::PointRadar>.
void BM_RadarKStrongestFilterScan(benchmark::State& state) {
  const auto scan = cfear::decodeOxfordScan(scanPath());
  cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
  pcl::PointCloud<cfear::PointRadar> cloud;
  for (auto _ : state) {
    filter.filterScan(scan, cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}

}  // namespace

BENCHMARK(BM_DecodeOxfordPng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCvImreadOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KStrongestBins)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KStrongestPoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RadarKStrongestFilterScan)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (!std::filesystem::exists(scanPath())) {
    std::fprintf(stderr,
                 "bench_k_strongest: error: %s: real Oxford scan not found (set CFEAR_DATA_DIR)\n",
                 scanPath().c_str());
    return 1;
  }
  // As the tools run: large buffers stay in the heap between scans (see tools/cli_args.cpp);
  // --default-allocator measures glibc's default behaviour instead.
  bool default_allocator = false;
  for (int i = 1; i < argc; ++i) default_allocator |= std::string(argv[i]) == "--default-allocator";
  if (!default_allocator) cfear::cli::keepLargeBuffersInTheHeap();
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) != "--default-allocator") rest.push_back(argv[i]);
  argc = static_cast<int>(rest.size());
  argv = rest.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
