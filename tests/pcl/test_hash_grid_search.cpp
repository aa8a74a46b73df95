// HashGridSearch against a plainly written brute force and against PCL's BruteForce and
// KdTree: uniform and clustered clouds, non-finite points, indices, max_nn, empty clouds,
// polymorphic use, and real filtered Oxford scans. Distances are 2-D and squared; ties go
// to the lower index.
#include <gtest/gtest.h>
#include <pcl/search/brute_force.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

// clang-format off: the template body, so that the test needs no libpcl_segmentation.
#include <pcl/segmentation/impl/extract_clusters.hpp>
// clang-format on

#include "cfear/datasets/scan_sequence.h"
#include "cfear/pcl/hash_grid_search.h"
#include "cfear/pcl/point_types.h"
#include "cfear/pcl/radar_k_strongest.h"
#include "test_data.h"

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Grid = cfear::HashGridSearch<pcl::PointXYZ>;
using Neighbours = std::vector<std::pair<float, int>>;  // (squared distance, index)

// The definition: every finite point (of `indices` if given) with its 2-D squared distance,
// computed as the grid computes it, ordered by (distance, index).
template <typename PointT>
Neighbours allByDistance(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                         float qx, float qy) {
  Neighbours all;
  const auto consider = [&](int i) {
    const PointT& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    const float dx = p.x - qx, dy = p.y - qy;
    all.push_back({dx * dx + dy * dy, i});
  };
  if (indices)
    for (int i : *indices) consider(i);
  else
    for (int i = 0; i < static_cast<int>(cloud.size()); ++i) consider(i);
  std::sort(all.begin(), all.end());
  return all;
}

Neighbours firstK(const Neighbours& all, std::size_t k) {
  return Neighbours(all.begin(), all.begin() + std::min(k, all.size()));
}

// PCL's rule: squared distance <= radius^2, nothing for radius <= 0.
template <typename Real>
Neighbours within(const Neighbours& all, Real radius, unsigned max_nn = 0) {
  Neighbours out;
  for (const auto& n : all)
    if (radius > 0 && n.first <= radius * radius) out.push_back(n);
  return max_nn ? firstK(out, max_nn) : out;
}

Neighbours zipped(const pcl::Indices& indices, const std::vector<float>& d2) {
  Neighbours out;
  for (std::size_t i = 0; i < indices.size(); ++i) out.push_back({d2[i], indices[i]});
  return out;
}

// Every query form of the grid equals the definition at (qx, qy).
template <typename PointT>
void expectMatchesReference(const cfear::HashGridSearch<PointT>& grid,
                            const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                            float qx, float qy, const std::vector<int>& ks,
                            const std::vector<double>& radii) {
  SCOPED_TRACE(::testing::Message()
               << "query (" << qx << ", " << qy << "), cell " << grid.getCellSize());
  const Neighbours all = allByDistance(cloud, indices, qx, qy);
  PointT q{};
  q.x = qx;
  q.y = qy;
  pcl::Indices idx{7, 7};
  std::vector<float> d2{1, 1};
  for (int k : ks) {
    ASSERT_EQ(grid.nearestKSearch(q, k, idx, d2),
              static_cast<int>(std::min<std::size_t>(k, all.size())));
    ASSERT_EQ(zipped(idx, d2), firstK(all, k)) << "k = " << k;
  }
  for (double r : radii) {
    ASSERT_EQ(grid.radiusSearch(q, r, idx, d2), static_cast<int>(within(all, r).size()));
    ASSERT_EQ(zipped(idx, d2), within(all, r)) << "radius = " << r;
    const Neighbours hot = within(all, static_cast<float>(r));
    int i = -1;
    float d = -1;
    ASSERT_EQ(grid.nearestWithin(qx, qy, static_cast<float>(r), i, d), !hot.empty())
        << "radius = " << r;
    if (!hot.empty()) {
      ASSERT_EQ(std::make_pair(d, i), hot.front()) << "radius = " << r;
    }
    Neighbours each;
    grid.forEachWithin(qx, qy, static_cast<float>(r), [&](int j, float dj) {
      each.push_back({dj, j});
    });
    std::sort(each.begin(), each.end());
    ASSERT_EQ(each, hot) << "radius = " << r;
  }
}

// Uniform x, y in [-half, half]; z random too, which the grid must ignore.
Cloud::Ptr uniformCloud(int n, float half, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half, half), uz(-5, 5);
  Cloud::Ptr cloud(new Cloud);
  for (int i = 0; i < n; ++i) cloud->push_back(pcl::PointXYZ(u(rng), u(rng), uz(rng)));
  return cloud;
}

// Points of the cloud, random points around it, points exactly on cell corners, and points
// far outside (the last two beyond the hashable range of 2^30 cells).
std::vector<std::pair<float, float>> queriesFor(const Cloud& cloud, float half, float cell,
                                                unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f * half, 1.5f * half);
  std::vector<std::pair<float, float>> q;
  for (std::size_t i = 0; i < cloud.size(); i += std::max<std::size_t>(1, cloud.size() / 15))
    q.push_back({cloud[i].x, cloud[i].y});
  for (int i = 0; i < 20; ++i) q.push_back({u(rng), u(rng)});
  for (int i = -2; i <= 2; ++i) q.push_back({i * cell, -i * cell});
  for (auto far :
       {std::pair<float, float>{1e4f, -3e3f}, {-2e6f, 1e6f}, {5e10f, 0}, {1e12f, -1e12f}})
    q.push_back(far);
  return q;
}

TEST(HashGridSearch, MatchesBruteForceOnUniformClouds) {
  for (unsigned seed : {1u, 2u, 3u})
    for (int n : {1, 7, 100, 3000})
      for (float cell : {3.0f, 0.4f, 17.0f}) {
        const float half = n < 100 ? 10.0f : 100.0f;
        const auto cloud = uniformCloud(n, half, seed);
        Grid grid(cell);
        grid.setInputCloud(cloud);
        ASSERT_EQ(grid.numPoints(), cloud->size());
        for (auto [x, y] : queriesFor(*cloud, half, cell, seed + 10))
          ASSERT_NO_FATAL_FAILURE(expectMatchesReference(grid, *cloud, nullptr, x, y, {1, 2, 5, 20},
                                                         {0.1, 0.5, 2.0, 3.0, 10.0}));
      }
}

TEST(HashGridSearch, AgreesWithPclBruteForce) {
  auto cloud = uniformCloud(2000, 60, 4);
  for (auto& p : *cloud) p.z = 0;  // BruteForce measures in 3-D
  Grid grid;
  grid.setInputCloud(cloud);
  pcl::search::BruteForce<pcl::PointXYZ> brute(true);
  brute.setInputCloud(cloud);
  pcl::Indices gi, bi;
  std::vector<float> gd, bd;
  for (auto [x, y] : queriesFor(*cloud, 60, 3, 5)) {
    const pcl::PointXYZ q(x, y, 0);
    for (int k : {1, 7, 20}) {
      grid.nearestKSearch(q, k, gi, gd);
      brute.nearestKSearch(q, k, bi, bd);
      ASSERT_EQ(gd, bd) << "k = " << k;  // BruteForce orders ties arbitrarily: compare distances
    }
    for (double r : {0.5, 3.0, 10.0}) {
      grid.radiusSearch(q, r, gi, gd);
      brute.radiusSearch(q, r, bi, bd);
      auto g = zipped(gi, gd), b = zipped(bi, bd);
      std::sort(b.begin(), b.end());
      ASSERT_EQ(g, b) << "radius = " << r;
    }
  }
}

TEST(HashGridSearch, ClusteredCloudWithDuplicatesBreaksTiesByIndex) {
  // Points on a 1.5 m lattice (so on cell borders for 3 m cells), each repeated 1-4 times,
  // plus tight clusters: many exactly equal distances. Queries on cell borders and half
  // cells; radii below half a cell take nearestWithin's 2 x 2 path (the odometry's), 1.46 m
  // in 3 m cells just under its limit.
  std::mt19937 rng(11);
  Cloud::Ptr cloud(new Cloud);
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int r = 0, n = 1 + (i * 7 + j * 3 + 100) % 4; r < n; ++r)
        cloud->push_back(pcl::PointXYZ(1.5f * i, 1.5f * j, 0));
  std::normal_distribution<float> g(0, 0.01f);
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 40; ++r)
      cloud->push_back(pcl::PointXYZ(3.0f * c + g(rng), -4.0f + g(rng), 0));
  std::shuffle(cloud->begin(), cloud->end(), rng);
  int ties_at_k = 0;
  for (float cell : {3.0f, 1.5f, 0.7f}) {
    Grid grid(cell);
    grid.setInputCloud(cloud);
    for (int i = -5; i <= 5; ++i)
      for (float x : {1.5f * i, 1.5f * i + 0.75f}) {
        const float y = 0.75f * i - 1.5f;
        for (int k = 1; k <= 20; ++k) {
          const auto all = allByDistance(*cloud, nullptr, x, y);
          ties_at_k += k < static_cast<int>(all.size()) && all[k - 1].first == all[k].first;
        }
        ASSERT_NO_FATAL_FAILURE(expectMatchesReference(grid, *cloud, nullptr, x, y,
                                                       {1, 2, 3, 4, 5, 7, 9, 12, 16, 20},
                                                       {0.1, 0.75, 1.46, 1.5, 2.25, 3.0, 4.5}));
      }
  }
  EXPECT_GT(ties_at_k, 100);  // the case above really exercised ties at the k-th place
}

TEST(HashGridSearch, SkipsNonFinitePointsAndQueries) {
  auto cloud = uniformCloud(600, 30, 6);
  const float nan = std::numeric_limits<float>::quiet_NaN(),
              inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < cloud->size(); i += 5)
    (*cloud)[i].data[(i / 5) % 3] = (i % 2) ? nan : -inf;
  cloud->is_dense = false;
  Grid grid;
  grid.setInputCloud(cloud);
  EXPECT_EQ(grid.numPoints(), 480u);
  for (auto [x, y] : queriesFor(*cloud, 30, 3, 7)) {
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    ASSERT_NO_FATAL_FAILURE(
        expectMatchesReference(grid, *cloud, nullptr, x, y, {1, 5, 20}, {1.0, 4.0, 50.0}));
  }
  pcl::Indices idx{1};
  std::vector<float> d2{1};
  EXPECT_EQ(grid.nearestKSearch(pcl::PointXYZ(nan, 0, 0), 3, idx, d2), 0);
  EXPECT_TRUE(idx.empty() && d2.empty());
  EXPECT_EQ(grid.radiusSearch(pcl::PointXYZ(0, inf, 0), 5, idx, d2), 0);
  int i;
  float d;
  EXPECT_FALSE(grid.nearestWithin(nan, 0, 5, i, d));
}

TEST(HashGridSearch, HonoursIndicesAndReturnsCloudIndices) {
  auto cloud = uniformCloud(1500, 50, 8);
  for (auto& p : *cloud) p.z = 0;
  pcl::IndicesPtr subset(new pcl::Indices);
  for (int i = 0; i < 1500; i += 3) subset->push_back(i);
  std::shuffle(subset->begin(), subset->end(), std::mt19937(9));
  Grid grid;
  grid.setInputCloud(cloud, subset);
  EXPECT_EQ(grid.numPoints(), subset->size());
  EXPECT_EQ(grid.getIndices(), subset);
  for (auto [x, y] : queriesFor(*cloud, 50, 3, 10))
    ASSERT_NO_FATAL_FAILURE(
        expectMatchesReference(grid, *cloud, subset.get(), x, y, {1, 4, 20}, {0.5, 3.0, 10.0}));
  // The base class's by-position overload: position 5 of the indices, as in BruteForce.
  pcl::search::BruteForce<pcl::PointXYZ> brute(true);
  brute.setInputCloud(cloud, subset);
  pcl::Indices gi, bi;
  std::vector<float> gd, bd;
  grid.nearestKSearch(5, 8, gi, gd);
  static_cast<pcl::search::Search<pcl::PointXYZ>&>(brute).nearestKSearch(5, 8, bi, bd);
  EXPECT_EQ(gd, bd);
  EXPECT_EQ(gi.front(), (*subset)[5]);
}

TEST(HashGridSearch, MaxNnKeepsTheNearestSortedOrNot) {
  const auto cloud = uniformCloud(3000, 20, 12);
  Grid grid;
  grid.setInputCloud(cloud);
  pcl::Indices idx;
  std::vector<float> d2;
  for (bool sorted : {true, false}) {
    grid.setSortedResults(sorted);
    for (auto [x, y] : queriesFor(*cloud, 20, 3, 13))
      for (unsigned max_nn : {1u, 3u, 50u, 100000u}) {
        const auto expected = within(allByDistance(*cloud, nullptr, x, y), 6.0, max_nn);
        grid.radiusSearch(pcl::PointXYZ(x, y, 0), 6.0, idx, d2, max_nn);
        auto got = zipped(idx, d2);
        if (!sorted) std::sort(got.begin(), got.end());
        ASSERT_EQ(got, expected) << "max_nn " << max_nn << " sorted " << sorted;
      }
  }
}

TEST(HashGridSearch, EmptyAndAllInvalidCloudsFindNothing) {
  Cloud::Ptr nan_cloud(new Cloud);
  nan_cloud->push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  Grid unset;  // no cloud yet
  for (const auto& cloud : {Cloud::Ptr(new Cloud), nan_cloud, Cloud::Ptr()}) {
    Grid grid;
    grid.setInputCloud(cloud);
    for (const Grid* g : {&grid, &unset}) {
      pcl::Indices idx{1, 2};
      std::vector<float> d2{1, 2};
      int i = 0;
      float d = 0;
      bool called = false;
      EXPECT_EQ(g->nearestKSearch(pcl::PointXYZ(0, 0, 0), 5, idx, d2), 0);
      EXPECT_TRUE(idx.empty() && d2.empty());
      EXPECT_EQ(g->radiusSearch(pcl::PointXYZ(0, 0, 0), 1e9, idx, d2), 0);
      EXPECT_FALSE(g->nearestWithin(0, 0, 1e9f, i, d));
      g->forEachWithin(0, 0, 1e9f, [&](int, float) { called = true; });
      EXPECT_FALSE(called);
      EXPECT_EQ(g->numPoints(), 0u);
    }
  }
}

TEST(HashGridSearch, CellSizeIsValidatedAndRebuildsTheGrid) {
  EXPECT_THROW(Grid(0.0), std::invalid_argument);
  EXPECT_THROW(Grid(-1.0), std::invalid_argument);
  EXPECT_THROW(Grid(std::numeric_limits<double>::infinity()), std::invalid_argument);
  const auto cloud = uniformCloud(800, 40, 14);
  Grid grid;
  EXPECT_EQ(grid.getName(), "HashGridSearch");
  grid.setInputCloud(cloud);
  // 1e-12 m cells leave almost every point unhashable (scanned linearly); 1e6 m is one cell.
  for (double cell : {1.0, 1e-12, 1e6}) {
    grid.setCellSize(cell);
    EXPECT_EQ(grid.getCellSize(), cell);
    for (auto [x, y] : queriesFor(*cloud, 40, 3, 15))
      ASSERT_NO_FATAL_FAILURE(
          expectMatchesReference(grid, *cloud, nullptr, x, y, {1, 6}, {2.0, 30.0}));
  }
}

TEST(HashGridSearch, WorksThroughTheSearchInterface) {
  auto cloud = uniformCloud(1200, 40, 16);
  for (auto& p : *cloud) p.z = 0;
  pcl::search::Search<pcl::PointXYZ>::Ptr grid(new Grid(2.0));
  grid->setInputCloud(cloud);
  EXPECT_EQ(grid->getName(), "HashGridSearch");
  EXPECT_TRUE(grid->getSortedResults());
  pcl::search::BruteForce<pcl::PointXYZ> brute_force(true);
  pcl::search::Search<pcl::PointXYZ>& brute = brute_force;  // BruteForce hides the overloads
  brute.setInputCloud(cloud);
  std::vector<pcl::Indices> gi, bi;
  std::vector<std::vector<float>> gd, bd;
  grid->nearestKSearch(*cloud, pcl::Indices(), 6, gi, gd);
  brute.nearestKSearch(*cloud, pcl::Indices(), 6, bi, bd);
  EXPECT_EQ(gd, bd);
  grid->radiusSearch(*cloud, pcl::Indices{3, 30, 300}, 4.0, gi, gd);
  brute.radiusSearch(*cloud, pcl::Indices{3, 30, 300}, 4.0, bi, bd);
  EXPECT_EQ(gd, bd);
  // A PCL algorithm that takes any Search: Euclidean clusters equal those with a k-d tree.
  pcl::search::Search<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> with_grid, with_tree;
  pcl::extractEuclideanClusters<pcl::PointXYZ>(*cloud, grid, 1.5f, with_grid, 1, 100000);
  pcl::extractEuclideanClusters<pcl::PointXYZ>(*cloud, tree, 1.5f, with_tree, 1, 100000);
  const auto sets = [](const std::vector<pcl::PointIndices>& c) {
    std::vector<pcl::Indices> s;
    for (const auto& pi : c) s.push_back(pi.indices);
    std::sort(s.begin(), s.end());
    return s;
  };
  EXPECT_GT(with_grid.size(), 10u);
  EXPECT_EQ(sets(with_grid), sets(with_tree));
}

TEST(HashGridSearch, InstantiatedForTheProjectsPointTypes) {
  pcl::PointCloud<cfear::PointSurface>::Ptr surfaces(new pcl::PointCloud<cfear::PointSurface>);
  pcl::PointCloud<pcl::PointXYZI>::Ptr xyzi(new pcl::PointCloud<pcl::PointXYZI>);
  for (int i = 0; i < 50; ++i) {
    cfear::PointSurface s{};
    s.x = 0.5f * i;
    s.y = -0.25f * i;
    surfaces->push_back(s);
    xyzi->push_back(pcl::PointXYZI(s.x, s.y, 0, 1));
  }
  cfear::HashGridSearch<cfear::PointSurface> a;
  a.setInputCloud(surfaces);
  cfear::HashGridSearch<pcl::PointXYZI> b;
  b.setInputCloud(xyzi);
  for (float x : {0.0f, 3.3f, 11.1f, 40.0f}) {
    ASSERT_NO_FATAL_FAILURE(
        expectMatchesReference(a, *surfaces, nullptr, x, 1.0f, {1, 3}, {0.6, 2.0}));
    ASSERT_NO_FATAL_FAILURE(expectMatchesReference(b, *xyzi, nullptr, x, 1.0f, {1, 3}, {0.6, 2.0}));
  }
}

class RealOxfordScans : public ::testing::Test {
 protected:
  void SetUp() override {
    CFEAR_REQUIRE_DATA("oxford_tiny");
    sequence_ = cfear::openScanSequence(cfear::test::dataPath("oxford_tiny"));
  }
  pcl::PointCloud<cfear::PointRadar>::Ptr filtered(std::size_t i) const {
    pcl::PointCloud<cfear::PointRadar>::Ptr cloud(new pcl::PointCloud<cfear::PointRadar>);
    cfear::RadarKStrongestFilter<cfear::PointRadar>().filterScan(sequence_->read(i), *cloud);
    return cloud;
  }
  std::unique_ptr<cfear::ScanSequence> sequence_;
};

TEST_F(RealOxfordScans, FilteredScansMatchBruteForceAndKdTree) {
  for (std::size_t s : {std::size_t{0}, sequence_->size() - 1}) {
    const auto scan = filtered(s);
    ASSERT_GT(scan->size(), 4000u);
    // Features-like subset (every 24th point, ~200) as the registration's target.
    pcl::IndicesPtr features(new pcl::Indices);
    for (std::size_t i = 0; i < scan->size(); i += 24) features->push_back(static_cast<int>(i));
    cfear::HashGridSearch<cfear::PointRadar> all_points, feature_points;
    all_points.setInputCloud(scan);
    feature_points.setInputCloud(scan, features);
    Cloud::Ptr xyz(new Cloud);
    for (const auto& p : *scan) xyz->push_back(pcl::PointXYZ(p.x, p.y, 0));
    pcl::search::KdTree<pcl::PointXYZ> tree;
    tree.setInputCloud(xyz);
    pcl::Indices gi, ti;
    std::vector<float> gd, td;
    for (std::size_t i = 0; i < scan->size(); i += 37) {
      // A point of the scan, and one moved as a small motion between scans would move it.
      for (auto [x, y] : {std::pair<float, float>{(*scan)[i].x, (*scan)[i].y},
                          {(*scan)[i].x + 0.7f, (*scan)[i].y - 1.3f}}) {
        ASSERT_NO_FATAL_FAILURE(
            expectMatchesReference(all_points, *scan, nullptr, x, y, {1, 5, 12}, {0.5, 2.0, 4.0}));
        ASSERT_NO_FATAL_FAILURE(expectMatchesReference(feature_points, *scan, features.get(), x, y,
                                                       {1, 5}, {2.0, 4.0}));
        cfear::PointRadar q{};
        q.x = x;
        q.y = y;
        all_points.nearestKSearch(q, 5, gi, gd);
        tree.nearestKSearch(pcl::PointXYZ(x, y, 0), 5, ti, td);
        ASSERT_EQ(gd.size(), td.size());
        for (std::size_t j = 0; j < gd.size(); ++j) ASSERT_NEAR(gd[j], td[j], 1e-5f * (1 + td[j]));
      }
    }
  }
}

}  // namespace
