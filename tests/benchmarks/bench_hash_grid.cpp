// HashGridSearch against PCL's k-d trees on a real filtered Oxford scan (~4800 points) and on
// ~200 feature-like points (every 24th), the registration's two target sizes:
//   build/<method>/<set>  building the search structure
//   query/<method>/<set>  200 "nearest within 2 m" queries, as the registration's association
//                         asks them (docs/method.md, step 4): target points moved by a small motion
// Single thread. A ratio table (time / HashGridSearch time) follows the usual output. Run:
//   build/tests/benchmarks/bench_hash_grid --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <flann/flann.hpp>
#include <map>
#include <string>

#include "cfear/datasets/scan_files.h"
#include "cfear/pcl/hash_grid_search.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/radar_k_strongest.h"

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
constexpr float kRadius_m = 2.0f;  // association radius after the first outer iteration
constexpr int kQueries = 200;

std::string scanPath() {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  return std::string(env && *env ? env : CFEAR_SHARED_DATA_DIR) +
         "/oxford_tiny/radar/1547131046353776.png";
}

struct Data {
  Cloud::Ptr target[2];  // [0] the filtered scan, [1] every 24th point
  Cloud queries[2];      // kQueries points per target, moved by 0.5 m and 1 degree
  bool ok = false;
};

const Data& data() {
  static const Data d = [] {
    Data d;
    if (!std::filesystem::exists(scanPath())) return d;
    pcl::PointCloud<cfear::PointRadar> filtered;
    cfear::RadarKStrongestFilter<cfear::PointRadar>().filterScan(
        cfear::decodeOxfordScan(scanPath()), filtered);
    for (auto& t : d.target) t.reset(new Cloud);
    for (std::size_t i = 0; i < filtered.size(); ++i) {
      d.target[0]->push_back(pcl::PointXYZ(filtered[i].x, filtered[i].y, 0));
      if (i % 24 == 0) d.target[1]->push_back(d.target[0]->back());
    }
    const float c = std::cos(0.0175f), s = std::sin(0.0175f);
    for (int set = 0; set < 2; ++set) {
      const Cloud& t = *d.target[set];
      for (int q = 0; q < kQueries; ++q) {
        const auto& p = t[(q * t.size()) / kQueries];
        d.queries[set].push_back(pcl::PointXYZ(c * p.x - s * p.y + 0.5f, s * p.x + c * p.y, 0));
      }
    }
    d.ok = true;
    return d;
  }();
  return d;
}

bool haveData(benchmark::State& state) {
  if (data().ok) return true;
  state.SkipWithError(
      ("real Oxford scan not found: " + scanPath() + " (set CFEAR_DATA_DIR)").c_str());
  return false;
}

void setCounters(benchmark::State& state, int set, int matched) {
  state.counters["points"] = static_cast<double>(data().target[set]->size());
  if (matched >= 0) state.counters["matched"] = matched;
}

void BM_BuildHashGrid(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  cfear::HashGridSearch<pcl::PointXYZ> grid(3.0);
  for (auto _ : state) {
    grid.setInputCloud(data().target[set]);
    benchmark::ClobberMemory();
  }
  setCounters(state, set, -1);
  state.counters["cells"] = static_cast<double>(grid.numCells());
}

template <typename Tree>
void BM_BuildTree(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  Tree tree;
  for (auto _ : state) {
    tree.setInputCloud(data().target[set]);
    benchmark::ClobberMemory();
  }
  setCounters(state, set, -1);
}

// Runs `nearest(query, index, sqr_distance) -> bool` over the query set each iteration.
template <typename Nearest>
void runQueries(benchmark::State& state, int set, Nearest&& nearest) {
  int matched = 0;
  for (auto _ : state) {
    matched = 0;
    for (const auto& q : data().queries[set]) {
      int index = -1;
      float d2 = 0;
      matched += nearest(q, index, d2);
      benchmark::DoNotOptimize(index);
    }
  }
  setCounters(state, set, matched);
}

void BM_QueryNearestWithin(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  cfear::HashGridSearch<pcl::PointXYZ> grid(3.0);
  grid.setInputCloud(data().target[set]);
  runQueries(state, set, [&](const pcl::PointXYZ& q, int& i, float& d2) {
    return grid.nearestWithin(q.x, q.y, kRadius_m, i, d2);
  });
}

void BM_QueryHashGridRadiusMaxNn1(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  cfear::HashGridSearch<pcl::PointXYZ> grid(3.0);
  grid.setInputCloud(data().target[set]);
  pcl::Indices idx;
  std::vector<float> d2s;
  runQueries(state, set, [&](const pcl::PointXYZ& q, int& i, float& d2) {
    if (grid.radiusSearch(q, kRadius_m, idx, d2s, 1) == 0) return false;
    i = idx[0];
    d2 = d2s[0];
    return true;
  });
}

void BM_QueryFlannRadiusMaxNn1(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(data().target[set]);
  pcl::Indices idx;
  std::vector<float> d2s;
  runQueries(state, set, [&](const pcl::PointXYZ& q, int& i, float& d2) {
    if (tree.radiusSearch(q, kRadius_m, idx, d2s, 1) == 0) return false;
    i = idx[0];
    d2 = d2s[0];
    return true;
  });
}

void BM_QueryFlannNearestK1(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(data().target[set]);
  pcl::Indices idx(1);
  std::vector<float> d2s(1);
  runQueries(state, set, [&](const pcl::PointXYZ& q, int& i, float& d2) {
    if (tree.nearestKSearch(q, 1, idx, d2s) == 0 || d2s[0] > kRadius_m * kRadius_m) return false;
    i = idx[0];
    d2 = d2s[0];
    return true;
  });
}

// The k-d tree PCL builds (FLANN's single index, leaf size 15) called directly: PCL's wrapper
// enters an OpenMP parallel region per query inside libpcl_kdtree (FLANN's knnSearch), which
// costs more than the search itself here; this TU is not built with OpenMP. The distance is
// a new type on purpose: instantiating FLANN's templates for PCL's own L2_Simple<float> here
// would interpose on libpcl_kdtree's copies and silently remove OpenMP from the PCL runs too.
struct L2SimpleHere : flann::L2_Simple<float> {};

void BM_QueryRawFlannK1(benchmark::State& state, int set) {
  if (!haveData(state)) return;
  const Cloud& t = *data().target[set];
  std::vector<float> xyz;
  for (const auto& p : t) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  flann::KDTreeSingleIndex<L2SimpleHere> index(flann::Matrix<float>(xyz.data(), t.size(), 3),
                                               flann::KDTreeSingleIndexParams(15));
  index.buildIndex();
  const flann::SearchParams params(-1, 0.0f);
  flann::KNNSimpleResultSet<float> result(1);
  runQueries(state, set, [&](const pcl::PointXYZ& q, int& i, float& d2) {
    result.clear();
    index.findNeighbors(result, q.data, params);
    std::size_t id = 0;
    result.copy(&id, &d2, 1);
    i = static_cast<int>(id);
    return d2 <= kRadius_m * kRadius_m;
  });
}

// The console output plus, at the end, each method's median (or mean, without repetitions)
// divided by the hash grid's, per stage and point set.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name != "median") continue;
      if (!aggregate && run.repetitions > 1) continue;
      times_us_[run.run_name.function_name] = run.GetAdjustedRealTime();  // stage/method/set
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n%-44s %12s %8s\n", "stage/method/set", "time_us", "ratio");
    for (const auto& [name, t] : times_us_) {
      const std::string stage = name.substr(0, name.find('/')), set = name.substr(name.rfind('/'));
      const auto base =
          times_us_.find(stage + (stage == "build" ? "/hash_grid" : "/nearestWithin") + set);
      if (base == times_us_.end())
        std::printf("%-44s %12.2f %8s\n", name.c_str(), t, "-");
      else
        std::printf("%-44s %12.2f %7.2fx\n", name.c_str(), t, t / base->second);
    }
  }

 private:
  std::map<std::string, double> times_us_;
};

}  // namespace

int main(int argc, char** argv) {
  const char* sets[2] = {"scan", "features"};
  for (int set = 0; set < 2; ++set) {
    const std::string s = sets[set];
    const auto add = [&](const std::string& name, void (*fn)(benchmark::State&, int)) {
      benchmark::RegisterBenchmark((name + "/" + s).c_str(), fn, set)
          ->Unit(benchmark::kMicrosecond);
    };
    add("build/hash_grid", BM_BuildHashGrid);
    add("build/KdTreeFLANN", BM_BuildTree<pcl::KdTreeFLANN<pcl::PointXYZ>>);
    add("build/search::KdTree", BM_BuildTree<pcl::search::KdTree<pcl::PointXYZ>>);
    add("query/nearestWithin", BM_QueryNearestWithin);
    add("query/hash_grid_radius_max_nn1", BM_QueryHashGridRadiusMaxNn1);
    add("query/FLANN_radius_max_nn1", BM_QueryFlannRadiusMaxNn1);
    add("query/FLANN_nearestK1_check", BM_QueryFlannNearestK1);
    add("query/raw_flann_k1_no_openmp", BM_QueryRawFlannK1);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
