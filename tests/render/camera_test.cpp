// Framing and following: the subject stays in the picture, the chase camera moves
// smoothly, the fixed camera stays put.

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "render/camera.h"

namespace adam::render {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// whether the whole sphere projects inside the picture: its centre and the points one
// radius away along the picture's axes as seen from the camera
bool in_frame(const Camera& camera, const Sphere& s) {
  const core::Vec3 forward = (camera.target - camera.eye).normalized();
  const core::Vec3 right = forward.cross(camera.up).normalized();
  const core::Vec3 up = right.cross(forward);
  for (const core::Vec3& offset : {core::Vec3::Zero().eval(), right, (-right).eval(), up, (-up).eval()}) {
    const auto p = project(camera, kWidth, kHeight, s.center + offset * s.radius);
    if (!p || p->x() < 0 || p->y() < 0 || p->x() > kWidth || p->y() > kHeight) return false;
  }
  return true;
}

TEST(Camera, ProjectPutsTheTargetAtTheCentre) {
  Camera c;
  c.eye = {2, -1, 1};
  c.target = {0.3, 0.2, 0.1};
  const auto p = project(c, kWidth, kHeight, c.target);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), kWidth / 2.0, 1e-9);
  EXPECT_NEAR(p->y(), kHeight / 2.0, 1e-9);
  // up in the world is up in the picture (smaller y); behind the camera is nothing
  EXPECT_LT(project(c, kWidth, kHeight, c.target + core::Vec3(0, 0, 0.1))->y(), kHeight / 2.0);
  EXPECT_FALSE(project(c, kWidth, kHeight, c.eye + (c.eye - c.target)));
}

TEST(Camera, BoundingSphereHoldsEveryCorner) {
  std::vector<Cube> cubes = {{core::Pose{core::Mat3::Identity(), {0, 0, 0.03}}, 0.06, {}},
                             {core::Pose{core::rotation_about(core::Vec3::UnitZ(), 30), {0.5, 0.2, 0.03}}, 0.06, {}}};
  const Sphere s = bounding_sphere(cubes);
  for (const auto& c : cubes)
    for (int i = 0; i < 8; ++i) {
      const core::Vec3 corner(i & 1 ? 0.03 : -0.03, i & 2 ? 0.03 : -0.03, i & 4 ? 0.03 : -0.03);
      EXPECT_LE((c.pose.apply(corner) - s.center).norm(), s.radius + 1e-12);
    }
  EXPECT_EQ(bounding_sphere({}).radius, 0.0);
}

TEST(Camera, ModeNamesRoundTrip) {
  for (CameraMode m : kCameraModes) EXPECT_EQ(camera_mode_from_name(camera_mode_name(m)), m);
  EXPECT_EQ(camera_mode_from_name("side"), CameraMode::side);
  EXPECT_FALSE(camera_mode_from_name("front"));
}

TEST(Camera, EveryModeFramesTheSubjectAtOnce) {
  const Sphere s{{0.4, -0.2, 0.1}, 0.3};
  for (CameraMode m : kCameraModes) {
    CameraDef def;
    def.mode = m;
    const Camera c = CameraRig(def).update(s, 0.0);
    EXPECT_TRUE(in_frame(c, s)) << camera_mode_name(m);
    // and fills a fair part of it
    const auto centre = project(c, kWidth, kHeight, s.center);
    const core::Vec3 side = (c.target - c.eye).cross(c.up).normalized();
    const auto edge = project(c, kWidth, kHeight, s.center + side * s.radius);
    EXPECT_GT((*edge - *centre).norm(), kHeight * 0.2) << camera_mode_name(m);
  }
  CameraDef top;
  top.mode = CameraMode::top;
  const Camera c = CameraRig(top).update(s, 0.0);
  EXPECT_NEAR((c.target - c.eye).normalized().z(), -1.0, 1e-12);
}

TEST(Camera, ChaseKeepsAFastSubjectInFrameAndMovesSmoothly) {
  CameraRig rig;
  core::Rng rng(7);
  const double dt = 1.0 / 30.0;
  // from rest to 0.5 m/s in 0.5 s, along a curve, the radius twitching as limbs would
  const auto centre = [](double t) {
    const double s = t < 0.5 ? 0.5 * t * t : 0.125 + 0.5 * (t - 0.5);
    return core::Vec3(s, 0.3 * std::sin(s), 0.05);
  };
  std::vector<core::Vec3> eyes;
  for (int k = 0; k < 300; ++k) {
    const Sphere s{centre(k * dt), 0.2 * (1.0 + 0.1 * (rng.uniform() - 0.5))};
    const Camera c = rig.update(s, dt);
    EXPECT_TRUE(in_frame(c, s)) << "frame " << k;
    eyes.push_back(c.eye);
  }
  // smooth: the frame-to-frame step changes little (second differences are small)
  double worst = 0.0;
  for (std::size_t k = 2; k < eyes.size(); ++k)
    worst = std::max(worst, (eyes[k] - 2.0 * eyes[k - 1] + eyes[k - 2]).norm());
  EXPECT_LT(worst, 0.002) << "m per frame per frame";
  // and it follows: in the end it is about as far from the subject as when it started
  EXPECT_NEAR((eyes.back() - centre(299 * dt)).norm(), (eyes.front() - centre(0)).norm(), 0.1);
}

TEST(Camera, ChaseIgnoresJitterOfTheSubject) {
  CameraRig rig;
  core::Rng rng(3);
  const Sphere still{{0, 0, 0.05}, 0.2};
  Camera first = rig.update(still, 1.0 / 30);
  Camera c = first;
  for (int k = 0; k < 60; ++k) {
    Sphere s = still;
    s.center += core::Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, 0.0) * 0.01;  // +-5 mm
    c = rig.update(s, 1.0 / 30);
  }
  EXPECT_LT((c.eye - first.eye).norm(), 0.004);
}

TEST(Camera, SideLooksLevelFromTheRightAndFollows) {
  CameraDef def;
  def.mode = CameraMode::side;
  CameraRig rig(def);
  const Sphere start{{0, 0, 0.05}, 0.2};
  const Camera first = rig.update(start, 1.0 / 30);
  const core::Vec3 view = (first.target - first.eye).normalized();
  EXPECT_NEAR(view.z(), 0.0, 1e-12) << "horizontal";
  EXPECT_NEAR(view.y(), 1.0, 1e-12) << "from -y toward +y";
  EXPECT_NEAR(first.eye.z(), start.center.z(), 1e-12);
  // the subject sits at the centre of the picture, and +x runs to the right
  const auto centre = project(first, kWidth, kHeight, start.center);
  EXPECT_NEAR(centre->x(), kWidth / 2.0, 1e-6);
  EXPECT_NEAR(centre->y(), kHeight / 2.0, 1e-6);
  EXPECT_GT(project(first, kWidth, kHeight, start.center + core::Vec3(0.1, 0, 0))->x(), kWidth / 2.0);
  // a subject that moved 1 m along x is followed: after 3 s the eye has moved with it
  Camera c = first;
  Sphere moved = start;
  moved.center.x() += 1.0;
  for (int k = 0; k < 90; ++k) c = rig.update(moved, 1.0 / 30);
  EXPECT_NEAR(c.eye.x() - first.eye.x(), 1.0, 0.01);
  EXPECT_NEAR((c.target - c.eye).normalized().z(), 0.0, 1e-12);
  EXPECT_TRUE(in_frame(c, moved));
}

TEST(Camera, FixedNeverMoves) {
  CameraDef def;
  def.mode = CameraMode::fixed;
  CameraRig rig(def);
  const Camera first = rig.update({{0, 0, 0}, 1.0}, 0.1);
  const Camera later = rig.update({{5, 5, 0}, 0.2}, 0.1);
  EXPECT_EQ(first.eye, later.eye);
  EXPECT_EQ(first.target, later.target);
}

}  // namespace
}  // namespace adam::render
