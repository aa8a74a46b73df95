// A point type of the user's own, through the header-only path (docs/pcl.md): with
// PCL_NO_PRECOMPILE defined before any PCL header, as PCL asks for its own templates.
#define PCL_NO_PRECOMPILE
#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include "cfear/pcl/point_to_distribution_registration.h"
#include "consumer/pcl/room.h"

struct EIGEN_ALIGN16 LidarLikePoint {
  PCL_ADD_POINT4D;
  float intensity;
  std::uint16_t ring;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
POINT_CLOUD_REGISTER_POINT_STRUCT(LidarLikePoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(std::uint16_t,
                                                                                     ring, ring))

namespace {

pcl::PointCloud<LidarLikePoint>::Ptr room(double x_m, double y_m) {
  auto cloud = roomSeenFrom<LidarLikePoint>(x_m, y_m);  // intensity 100: the type has one
  for (auto& p : *cloud) p.ring = 3;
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
