// A point type of the user's own, through the header-only path (docs/pcl.md): with
// PCL_NO_PRECOMPILE defined before any PCL header, as PCL asks for its own templates.
#define PCL_NO_PRECOMPILE
#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include <cmath>
#include <random>

#include "cfear/pcl/point_to_distribution_registration.h"

struct EIGEN_ALIGN16 LidarLikePoint {
  PCL_ADD_POINT4D;
  float intensity;
  std::uint16_t ring;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
POINT_CLOUD_REGISTER_POINT_STRUCT(LidarLikePoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(
                                      std::uint16_t, ring, ring))

namespace {

pcl::PointCloud<LidarLikePoint>::Ptr room(double x_m, double y_m) {
  pcl::PointCloud<LidarLikePoint>::Ptr cloud(new pcl::PointCloud<LidarLikePoint>);
  std::mt19937 rng(5);  // 5 cm of scatter across the walls, the same in both views
  std::normal_distribution<double> scatter(0.0, 0.05);
  auto add = [&](double x, double y) {
    LidarLikePoint p;
    p.x = static_cast<float>(x + scatter(rng) - x_m);
    p.y = static_cast<float>(y + scatter(rng) - y_m);
    p.z = 0;
    p.intensity = 100;  // used: the type has an intensity field
    p.ring = 3;
    cloud->push_back(p);
  };
  for (double s = -20; s <= 20; s += 0.1) add(s, -20), add(s, 20), add(-20, s), add(20, s);
  std::uniform_real_distribution<double> place(-17, 17), angle(0, M_PI);  // pieces of wall
  for (int i = 0; i < 40; ++i) {
    const double cx = place(rng), cy = place(rng), a = angle(rng);
    for (double s = -1.5; s <= 1.5; s += 0.1) add(cx + s * std::cos(a), cy + s * std::sin(a));
  }
  return cloud;
}

TEST(RegistrationCustomPoint, HeaderOnlyPathRegistersAUsersType) {
  cfear::PointToDistributionRegistration<LidarLikePoint, LidarLikePoint> reg;
  reg.setInputTarget(room(0, 0));
  reg.setInputSource(room(0.5, -0.8));
  pcl::PointCloud<LidarLikePoint> aligned;
  reg.align(aligned);
  ASSERT_TRUE(reg.hasConverged()) << cfear::stopReasonName(reg.getStopReason());
  EXPECT_NEAR(reg.getFinalTransformation()(0, 3), 0.5, 0.02);
  EXPECT_NEAR(reg.getFinalTransformation()(1, 3), -0.8, 0.02);
  EXPECT_EQ(aligned[0].ring, 3);  // the other fields travel with the points
}

}  // namespace
