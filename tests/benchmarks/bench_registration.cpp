// Median times of CFEAR's registration steps on the real Oxford scans, single thread: the
// surface points of one scan and one registration against 4 and 10 keyframes (the CFEAR-3
// P2D and CFEAR-CTF-S10 settings), as the odometry runs them (cfear::core: Core*), and through
// the PCL classes (Pcl*: GridNormalEstimation, PointToDistributionRegistration, with the hash
// grid and with FLANN's k-d tree).
//   build/tests/benchmarks/bench_registration --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/features/grid_features.h"
#include "cfear/features/k_strongest.h"
#include "cfear/pcl/grid_normal_estimation.h"
#include "cfear/pcl/point_to_distribution_registration.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "cfear/registration/keyframe.h"
#include "cfear/registration/scan_to_keyframes.h"

namespace {

using Surface = pcl::PointCloud<cfear::PointSurface>;
using Registration =
    cfear::PointToDistributionRegistration<cfear::PointSurface, cfear::PointSurface>;

struct Data {
  std::vector<pcl::PointCloud<cfear::PointRadar>::Ptr> points;
  std::vector<Surface::Ptr> features;
  std::vector<cfear::RadarPoints> core_points;
  std::vector<std::vector<cfear::SurfaceFeature>> core_features;
  cfear::Trajectory gt;
  bool ok = false;
};

const Data& data() {
  static Data d = [] {
    Data d;
    const char* env = std::getenv("CFEAR_DATA_DIR");
    const std::string folder =
        std::string(env && *env ? env : CFEAR_SHARED_DATA_DIR) + "/oxford_tiny";
    if (!std::filesystem::exists(folder)) return d;
    const auto seq = cfear::openScanSequence(folder);
    cfear::RadarKStrongestFilter<cfear::PointRadar> filter;
    for (std::size_t i = 0; i < seq->size(); ++i) {
      d.points.emplace_back(new pcl::PointCloud<cfear::PointRadar>);
      filter.filterScan(seq->read(i), *d.points.back());
      cfear::GridNormalEstimation<cfear::PointRadar> est;
      est.setInputCloud(d.points.back());
      d.features.emplace_back(new Surface);
      est.compute(*d.features.back());
      d.core_points.emplace_back();
      cfear::kStrongestPoints(seq->read(i), {}, d.core_points.back());
      d.core_features.push_back(cfear::gridSurfaceFeatures(d.core_points.back(), {}));
    }
    d.gt = *seq->groundTruth();
    d.ok = true;
    return d;
  }();
  return d;
}

void BM_CoreGridFeatures(benchmark::State& state) {
  if (!data().ok) return state.SkipWithError("../shared/data/oxford_tiny not found");
  cfear::GridFeatureExtractor extractor;
  std::vector<cfear::SurfaceFeature> out;
  for (auto _ : state) {
    extractor.extract(data().core_points[0], {}, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["features"] = static_cast<double>(out.size());
}

// Scan 10 against keyframes 10-n .. 9 at their ground-truth poses, from a constant-velocity
// guess: the odometry's registration call (the keyframes and their hash grids built once).
void BM_CoreRegisterToKeyframes(benchmark::State& state) {
  if (!data().ok) return state.SkipWithError("../shared/data/oxford_tiny not found");
  const int n = static_cast<int>(state.range(0));
  cfear::RegistrationParams p;
  p.coarse_to_fine = state.range(1) != 0;
  const auto& gt = data().gt;
  std::vector<std::unique_ptr<cfear::Keyframe>> keyframes;
  std::vector<cfear::KeyframeView> views;
  for (int k = 10 - n; k < 10; ++k) {
    keyframes.push_back(std::make_unique<cfear::Keyframe>(data().core_features[k],
                                                          cfear::Se2::fromMatrix(gt[k].pose), p));
    views.push_back(keyframes.back()->view());
  }
  const cfear::Se2 guess =
      cfear::Se2::fromMatrix(gt[9].pose * cfear::rigidInverse(gt[8].pose) * gt[9].pose);
  cfear::RegistrationResult r;
  for (auto _ : state) {
    r = cfear::registerToKeyframes(data().core_features[10], views, guess, p);
    benchmark::DoNotOptimize(r.pose);
  }
  state.counters["outer"] = r.outer_iterations;
  state.counters["inner"] = r.inner_iterations;
  state.counters["corr"] = r.correspondences;
}

void BM_GridFeatures(benchmark::State& state) {
  if (!data().ok) return state.SkipWithError("../shared/data/oxford_tiny not found");
  cfear::GridNormalEstimation<cfear::PointRadar> est;
  est.setInputCloud(data().points[0]);
  Surface out;
  for (auto _ : state) {
    est.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["features"] = static_cast<double>(out.size());
}

// Scan 10 against keyframes 10-n .. 9 at their ground-truth poses, from a constant-velocity
// guess; the keyframes are added once, as in the odometry.
void BM_RegisterToKeyframes(benchmark::State& state) {
  if (!data().ok) return state.SkipWithError("../shared/data/oxford_tiny not found");
  const int n = static_cast<int>(state.range(0));
  const bool ctf = state.range(1) != 0;
  const bool kdtree = state.range(2) != 0;
  Registration reg;
  cfear::RegistrationParams p;
  p.coarse_to_fine = ctf;
  reg.setRegistrationParams(p);
  reg.setNeighbourSearch(kdtree ? Registration::NeighbourSearch::kKdTree
                                : Registration::NeighbourSearch::kHashGrid);
  for (int k = 10 - n; k < 10; ++k)
    reg.addKeyframe(data().features[k], data().gt[k].pose.cast<float>());
  reg.setInputSource(data().features[10]);
  const auto& gt = data().gt;
  const Eigen::Matrix4f guess =
      (gt[9].pose * cfear::rigidInverse(gt[8].pose) * gt[9].pose).cast<float>();
  Surface aligned;
  for (auto _ : state) {
    reg.align(aligned, guess);
    benchmark::DoNotOptimize(reg.getFinalTransformation());
  }
  state.counters["outer"] = reg.getResult().outer_iterations;
  state.counters["inner"] = reg.getResult().inner_iterations;
  state.counters["corr"] = reg.getResult().correspondences;
}

}  // namespace

BENCHMARK(BM_CoreGridFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoreRegisterToKeyframes)
    ->ArgNames({"keyframes", "ctf"})
    ->Args({4, 0})
    ->Args({10, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegisterToKeyframes)
    ->ArgNames({"keyframes", "ctf", "kdtree"})
    ->Args({4, 0, 0})
    ->Args({10, 1, 0})
    ->Args({4, 0, 1})
    ->Args({10, 1, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
