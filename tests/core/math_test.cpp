#include "core/math.h"

#include <gtest/gtest.h>

namespace adam::core {
namespace {

TEST(Math, QuarterTurnsAreExact) {
  EXPECT_EQ(cos_deg(90), 0.0);
  EXPECT_EQ(sin_deg(90), 1.0);
  EXPECT_EQ(cos_deg(180), -1.0);
  EXPECT_EQ(sin_deg(-90), -1.0);
  EXPECT_EQ(cos_deg(450), 0.0);
  EXPECT_NEAR(cos_deg(60), 0.5, 1e-15);
}

TEST(Math, RotationFollowsTheRightHandRule) {
  const Mat3 r = rotation_about(Vec3::UnitZ(), 90);
  EXPECT_EQ(r * Vec3::UnitX(), Vec3::UnitY());
  EXPECT_EQ(r * Vec3::UnitY(), -Vec3::UnitX());
  const Mat3 ry = rotation_about(Vec3::UnitY(), 90);
  EXPECT_EQ(ry * Vec3::UnitZ(), Vec3::UnitX());
  const Mat3 any = rotation_about(Vec3(1, 2, 3).normalized(), 37);
  EXPECT_NEAR((any * any.transpose() - Mat3::Identity()).norm(), 0, 1e-14);
  EXPECT_NEAR(any.determinant(), 1, 1e-14);
}

TEST(Math, PoseComposition) {
  const Pose a{rotation_about(Vec3::UnitZ(), 90), Vec3(1, 0, 0)};
  const Pose b{Mat3::Identity(), Vec3(1, 0, 0)};
  EXPECT_EQ((a * b).apply(Vec3::Zero()), Vec3(1, 1, 0));
}

}  // namespace
}  // namespace adam::core
