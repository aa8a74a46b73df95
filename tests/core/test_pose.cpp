// pose.h: the SE(2) type of the pipeline against the 4x4 matrices it stands for (the same
// bits, the group laws), and the 3-D conventions the formats and ground-truth readers rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfear/angles.h"
#include "cfear/pose.h"

namespace {

using cfear::Se2;

// Random poses, including large translations and angles beyond +-pi.
std::vector<Se2> randomPoses(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-5000, 5000), yaw(-7, 7);
  std::vector<Se2> poses;
  for (int i = 0; i < n; ++i) poses.push_back({xy(rng), xy(rng), yaw(rng)});
  poses.push_back({0, 0, 0});
  poses.push_back({1e-12, -3, cfear::kPi});
  return poses;
}

void expectSameBits(const Se2& a, const Se2& b, const char* what) {
  EXPECT_EQ(a.x_m, b.x_m) << what;
  EXPECT_EQ(a.y_m, b.y_m) << what;
  EXPECT_EQ(a.yaw_rad, b.yaw_rad) << what;
}

// The odometry composes poses as Se2 and writes them as matrices: both forms must agree to the
// last bit, so a trajectory does not depend on which form a computation took.
TEST(Se2, OperationsGiveTheBitsOfTheMatrixProducts) {
  const auto poses = randomPoses(200, 3);
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const Se2& a = poses[i];
    const Se2& b = poses[i + 1];
    expectSameBits(a * b, Se2::fromMatrix(a.matrix() * b.matrix()), "compose");
    expectSameBits(a.inverse(), Se2::fromMatrix(cfear::rigidInverse(a.matrix())), "inverse");
    expectSameBits(cfear::between(a, b),
                   Se2::fromMatrix(cfear::rigidInverse(a.matrix()) * b.matrix()), "between");
    const Eigen::Vector2d p(b.x_m, b.y_m);
    const Eigen::Vector4d q = a.matrix() * Eigen::Vector4d(p.x(), p.y(), 0, 1);
    EXPECT_EQ((a * p).x(), q.x());
    EXPECT_EQ((a * p).y(), q.y());
  }
}

TEST(Se2, GroupLawsAndAnglesInRange) {
  const auto poses = randomPoses(100, 5);
  for (std::size_t i = 0; i + 2 < poses.size(); ++i) {
    const Se2 &a = poses[i], &b = poses[i + 1], &c = poses[i + 2];
    const Se2 identity = a * a.inverse();
    EXPECT_NEAR(identity.x_m, 0, 1e-9);
    EXPECT_NEAR(identity.y_m, 0, 1e-9);
    EXPECT_NEAR(identity.yaw_rad, 0, 1e-12);
    const Se2 left = (a * b) * c, right = a * (b * c);
    EXPECT_NEAR(left.x_m, right.x_m, 1e-9);
    EXPECT_NEAR(left.y_m, right.y_m, 1e-9);
    EXPECT_NEAR(std::remainder(left.yaw_rad - right.yaw_rad, cfear::kTwoPi), 0, 1e-12);
    const Se2 ab = a * cfear::between(a, b);  // a * (a^-1 b) = b
    EXPECT_NEAR(ab.x_m, b.x_m, 1e-9);
    EXPECT_NEAR(ab.y_m, b.y_m, 1e-9);
    EXPECT_NEAR(std::remainder(ab.yaw_rad - b.yaw_rad, cfear::kTwoPi), 0, 1e-12);
    for (const Se2& r : {a * b, a.inverse(), cfear::between(a, b)}) {
      EXPECT_GT(r.yaw_rad, -cfear::kPi - 1e-15);
      EXPECT_LE(r.yaw_rad, cfear::kPi);
    }
  }
}

// Known answers: a quarter turn left, then 2 m forward ends 2 m to the left.
TEST(Se2, KnownCompositionsAndScaling) {
  const Se2 turn{0, 0, cfear::kPi / 2}, forward{2, 0, 0};
  const Se2 r = turn * forward;
  EXPECT_NEAR(r.x_m, 0, 1e-15);
  EXPECT_NEAR(r.y_m, 2, 1e-15);
  EXPECT_NEAR(r.yaw_rad, cfear::kPi / 2, 1e-15);
  const Se2 back = cfear::between(r, turn);
  EXPECT_NEAR(back.x_m, -2, 1e-15);
  EXPECT_NEAR(back.y_m, 0, 1e-15);
  const Se2 half = Se2{1.0, -0.5, 0.2}.scaled(0.5);
  EXPECT_EQ(half.x_m, 0.5);
  EXPECT_EQ(half.y_m, -0.25);
  EXPECT_EQ(half.yaw_rad, 0.1);
  EXPECT_TRUE(Se2{}.matrix().isIdentity());
  EXPECT_FALSE((Se2{NAN, 0, 0}).allFinite());
}

TEST(Se2, FromMatrixIsTheInverseOfMatrix) {
  const auto q = Se2::fromMatrix(Se2{3.5, -2.25, 2.9}.matrix());
  EXPECT_DOUBLE_EQ(q.x_m, 3.5);
  EXPECT_DOUBLE_EQ(q.y_m, -2.25);
  EXPECT_NEAR(q.yaw_rad, 2.9, 1e-15);
}

// Oxford's SDK convention R = Rz(yaw) Ry(pitch) Rx(roll): a pure yaw of +90 deg maps x to y,
// and with both yaw and pitch the order matters, so check one mixed case against the product.
TEST(Pose, XyzRpyIsZyxIntrinsic) {
  const Eigen::Matrix4d T = cfear::poseFromXyzRpy(1, 2, 3, 0, 0, cfear::kPi / 2);
  EXPECT_TRUE(
      (T.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(Eigen::Vector3d(T.topRightCorner<3, 1>()), Eigen::Vector3d(1, 2, 3));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  const Eigen::Matrix3d R = cfear::poseFromXyzRpy(0, 0, 0, 0.1, 0.2, 0.3).topLeftCorner<3, 3>();
  EXPECT_TRUE(R.isApprox(expected, 1e-15));
}

TEST(Pose, RigidInversePathLengthRelativeToFirstAndPlanarized) {
  cfear::Trajectory t;
  for (int i = 0; i < 20; ++i)
    t.push_back(
        {1547131046353776LL + 250123LL * i,
         cfear::poseFromXyzRpy(1234.5 * std::sin(0.3 * i), -987.6 * i / 7.0, 3.1 * std::cos(i),
                               0.3 + 0.1 * i, -0.7 + 0.05 * i, -3.0 + 0.31 * i)});
  for (const auto& p : t)
    EXPECT_TRUE(
        (cfear::rigidInverse(p.pose) * p.pose).isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  cfear::Trajectory line(4);
  for (int i = 0; i < 4; ++i) line[i].pose = Se2{3.0 * i, 4.0 * i, 0.2 * i}.matrix();
  EXPECT_DOUBLE_EQ(cfear::pathLength_m(line), 15.0);  // three steps of a 3-4-5 triangle
  EXPECT_EQ(cfear::pathLength_m({}), 0.0);
  const auto rel = cfear::relativeToFirst(t);
  ASSERT_EQ(rel.size(), t.size());
  EXPECT_TRUE(rel[0].pose.isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  EXPECT_EQ(rel[5].timestamp_us, t[5].timestamp_us);
  // Relative motion between two poses is unchanged by re-basing.
  EXPECT_TRUE((cfear::rigidInverse(rel[4].pose) * rel[5].pose)
                  .isApprox(cfear::rigidInverse(t[4].pose) * t[5].pose, 1e-9));
  EXPECT_NEAR(cfear::pathLength_m(rel), cfear::pathLength_m(t), 1e-6);
  // Planarized: x, y and the heading of the x axis kept, z, roll and pitch gone.
  const auto flat = cfear::planarized(t);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Se2 a = Se2::fromMatrix(t[i].pose), b = Se2::fromMatrix(flat[i].pose);
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.y_m, b.y_m);
    EXPECT_NEAR(a.yaw_rad, b.yaw_rad, 1e-15);
    EXPECT_EQ(flat[i].pose(2, 3), 0.0);
    EXPECT_EQ(flat[i].pose(2, 2), 1.0);
  }
}

}  // namespace
