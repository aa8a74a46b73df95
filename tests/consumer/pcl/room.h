#pragma once
// A square room 40 m across with 40 pieces of wall inside, sampled every 10 cm with 5 cm of
// scatter, seen from (x, y): the same world in every view, so the motion between two views is
// known exactly.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <random>

inline pcl::PointCloud<pcl::PointXYZ>::Ptr roomSeenFrom(double x_m, double y_m) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::mt19937 rng(5);
  std::normal_distribution<double> scatter(0.0, 0.05);
  auto add = [&](double x, double y) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(x + scatter(rng) - x_m),
                                   static_cast<float>(y + scatter(rng) - y_m), 0.0f));
  };
  for (double s = -20; s <= 20; s += 0.1) add(s, -20), add(s, 20), add(-20, s), add(20, s);
  std::uniform_real_distribution<double> place(-17, 17), angle(0, M_PI);
  for (int i = 0; i < 40; ++i) {
    const double cx = place(rng), cy = place(rng), a = angle(rng);
    for (double s = -1.5; s <= 1.5; s += 0.1) add(cx + s * std::cos(a), cy + s * std::sin(a));
  }
  return cloud;
}
