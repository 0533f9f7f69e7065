#include "robot/module.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"

namespace adam::robot {
namespace {

using core::Vec3;
constexpr double L = 0.06;

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got (" << a.transpose() << ") want (" << b.transpose() << ")";
}

TEST(Module, FaceTableMatchesTheSpec) {
  // docs/script.md: P0-P4 on A, P5-P9 on B, normals and reference directions
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  const Vec3 n[10] = {-x, y, -y, z, -z, x, y, -y, z, -z};
  const Vec3 u[10] = {z, z, z, x, x, z, z, z, x, x};
  for (int f = 0; f < kFaceCount; ++f) {
    EXPECT_EQ(face_info(f).cube, f < 5 ? Cube::a : Cube::b) << "P" << f;
    EXPECT_EQ(face_info(f).normal, n[f]) << "P" << f;
    EXPECT_EQ(face_info(f).up, u[f]) << "P" << f;
  }
}

TEST(Module, StraightFaceCentres) {
  expect_near(face_frame(0, 0, L).center, Vec3(-L, 0, 0));
  expect_near(face_frame(1, 0, L).center, Vec3(-L / 2, L / 2, 0));
  expect_near(face_frame(3, 0, L).center, Vec3(-L / 2, 0, L / 2));
  expect_near(face_frame(5, 0, L).center, Vec3(L, 0, 0));
  expect_near(face_frame(9, 0, L).center, Vec3(L / 2, 0, -L / 2));
}

TEST(Module, InitialAngleTurnsOnlyCubeB) {
  // theta = 90 turns B about +y: B's +x face then points down
  const FaceFrame p5 = face_frame(5, 90, L);
  expect_near(p5.center, Vec3(0, 0, -L));
  expect_near(p5.normal, Vec3(0, 0, -1));
  expect_near(p5.up, Vec3(1, 0, 0));
  const FaceFrame p8 = face_frame(8, 90, L);
  expect_near(p8.center, Vec3(L / 2, 0, -L / 2));
  expect_near(p8.normal, Vec3(1, 0, 0));
  // -90: B points up
  expect_near(face_frame(5, -90, L).center, Vec3(0, 0, L));
  // P6/P7 (the y faces) only move with B's centre
  expect_near(face_frame(6, 30, L).normal, Vec3(0, 1, 0));
  for (int f = 0; f < 5; ++f) {
    expect_near(face_frame(f, 60, L).center, face_frame(f, 0, L).center);
    expect_near(face_frame(f, 60, L).normal, face_frame(f, 0, L).normal);
  }
}

// the attach rule, checked on the pose attach_pose returns
TEST(Module, EveryFaceAndOrientObeysTheAttachRule) {
  const core::Pose parent{core::rotation_about(Vec3(1, 1, 0).normalized(), 25), Vec3(0.3, -0.2, 0.1)};
  for (double parent_angle : {0.0, 40.0, -90.0})
    for (int pf = 0; pf < kFaceCount; ++pf)
      for (int cf = 0; cf < kFaceCount; ++cf)
        for (int k = 0; k < kOrientCount; ++k) {
          const double child_angle = cf % 3 == 0 ? 0.0 : -35.0;
          const core::Pose c = attach_pose(parent, parent_angle, pf, cf, k, child_angle, L);
          SCOPED_TRACE(::testing::Message() << "P" << pf << " -> P" << cf << " orient " << k);
          // a proper rotation
          EXPECT_NEAR((c.rotation * c.rotation.transpose() - core::Mat3::Identity()).norm(), 0, 1e-12);
          EXPECT_NEAR(c.rotation.determinant(), 1, 1e-12);
          const FaceFrame p = face_frame(pf, parent_angle, L);
          const FaceFrame q = face_frame(cf, child_angle, L);
          const Vec3 np = parent.apply_direction(p.normal), up = parent.apply_direction(p.up);
          const Vec3 nc = c.apply_direction(q.normal), uc = c.apply_direction(q.up);
          // centre on centre, normals opposite
          expect_near(c.apply(q.center), parent.apply(p.center));
          expect_near(nc, -np);
          // u turned k quarter turns about the parent's normal (right-hand rule)
          const double turn = core::rad_to_deg(std::atan2(np.dot(up.cross(uc)), up.dot(uc)));
          const double want = k <= 2 ? 90.0 * k : -90.0;
          EXPECT_NEAR(std::fabs(std::remainder(turn - want, 360.0)), 0, 1e-9) << turn;
        }
}

TEST(Module, HandWorkedAttachments) {
  const core::Pose origin;
  // straight chain: P5 -> P0 puts the child one module further along x
  const core::Pose a = attach_pose(origin, 0, 5, 0, 0, 0, L);
  expect_near(a.position, Vec3(2 * L, 0, 0));
  EXPECT_NEAR((a.rotation - core::Mat3::Identity()).norm(), 0, 1e-15);
  // on top of cube A: P3 -> P4 stacks the child one edge up
  const core::Pose b = attach_pose(origin, 0, 3, 4, 0, 0, L);
  expect_near(b.position, Vec3(0, 0, L));
  EXPECT_NEAR((b.rotation - core::Mat3::Identity()).norm(), 0, 1e-15);
  // parent bent 90 degrees: the child hangs below B, its x axis pointing down
  const core::Pose c = attach_pose(origin, 90, 5, 0, 0, 0, L);
  expect_near(c.position, Vec3(0, 0, -2 * L));
  expect_near(c.rotation.col(0), Vec3(0, 0, -1));
  expect_near(c.rotation.col(1), Vec3(0, 1, 0));
  expect_near(c.rotation.col(2), Vec3(1, 0, 0));
  // orient 1 on P5 -> P0: the child's hinge axis turns from y to z
  const core::Pose d = attach_pose(origin, 0, 5, 0, 1, 0, L);
  expect_near(d.rotation.col(1), Vec3(0, 0, 1));
  expect_near(d.rotation.col(0), Vec3(1, 0, 0));
}

TEST(Module, KindNames) {
  for (Kind k : {Kind::rigid, Kind::elastic, Kind::powered}) EXPECT_EQ(kind_from_name(kind_name(k)), k);
  EXPECT_FALSE(kind_from_name("springy"));
}

}  // namespace
}  // namespace adam::robot
