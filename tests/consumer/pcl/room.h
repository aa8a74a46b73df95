#pragma once
// A square room 40 m across with 40 pieces of wall inside, sampled every 10 cm with 5 cm of
// scatter, seen from (x, y): the same world in every view, so the motion between two views is
// known exactly. For any PCL point type with x, y, z (and intensity, set to 100, when it has
// one); shared by the outside consumer's ports and tests/pcl.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <random>

#include "cfear/angles.h"
#include "cfear/pcl/impl/point_fields.hpp"  // HasIntensity, installed with the PCL classes

template <typename PointT = pcl::PointXYZ>
typename pcl::PointCloud<PointT>::Ptr roomSeenFrom(double x_m, double y_m) {
  typename pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>);
  std::mt19937 rng(5);
  std::normal_distribution<double> scatter(0.0, 0.05);
  auto add = [&](double x, double y) {
    PointT p;
    p.x = static_cast<float>(x + scatter(rng) - x_m);
    p.y = static_cast<float>(y + scatter(rng) - y_m);
    p.z = 0;
    if constexpr (cfear::detail::HasIntensity<PointT>::value) p.intensity = 100;  // weighted
    cloud->push_back(p);
  };
  for (double s = -20; s <= 20; s += 0.1) add(s, -20), add(s, 20), add(-20, s), add(20, s);
  std::uniform_real_distribution<double> place(-17, 17), angle(0, cfear::kPi);
  for (int i = 0; i < 40; ++i) {
    const double cx = place(rng), cy = place(rng), a = angle(rng);
    for (double s = -1.5; s <= 1.5; s += 0.1) add(cx + s * std::cos(a), cy + s * std::sin(a));
  }
  return cloud;
}
