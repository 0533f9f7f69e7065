// The CPU side of a frame: instances where the scene says, the shadow patch under the
// shadows, and the rectangle the robot covers on screen.

#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/detail/frame.h"

namespace adam::render::detail {
namespace {

Scene two_cubes() {
  Scene s;
  s.cubes = {{core::Pose{core::Mat3::Identity(), {0.0, 0.0, 0.03}}, 0.06, kRigidColour},
             {core::Pose{core::rotation_about(core::Vec3::UnitZ(), 30.0), {0.2, 0.1, 0.25}}, 0.06, kElasticColour}};
  s.hinges = {HingeMark{}};
  s.path = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0, 0}, {0.2, 0.05, 0}};
  s.camera = CameraRig().update(bounding_sphere(s.cubes), 0.0);
  return s;
}

core::Vec3 translation(const Instance& i) { return {i.model[12], i.model[13], i.model[14]}; }

TEST(Frame, InstancesFollowTheScene) {
  const Scene s = two_cubes();
  const Instances in = make_instances(s);
  ASSERT_EQ(in.cubes.size(), 2u);
  ASSERT_EQ(in.rods.size(), 1u);
  EXPECT_EQ(in.trail.size(), 2u) << "a piece of zero length is left out";
  EXPECT_TRUE(translation(in.cubes[1]).isApprox(core::Vec3(0.2, 0.1, 0.25), 1e-6));
  // drawn a little smaller than the cube, so that neighbours leave a seam
  const double drawn = Eigen::Vector3d(in.cubes[0].model[0], in.cubes[0].model[1], in.cubes[0].model[2]).norm();
  EXPECT_LT(drawn, 0.06);
  EXPECT_GT(drawn, 0.055);
  EXPECT_EQ(in.cubes[0].colour[3], 1.0f);  // seams
  EXPECT_EQ(in.trail[0].colour[3], 0.5f);  // soft sides
  EXPECT_EQ(in.rods[0].colour[3], 0.0f);
  // the first piece of trail runs from 0 to 0.1 along x, flat on the ground
  EXPECT_TRUE(translation(in.trail[0]).head<2>().isApprox(Eigen::Vector2d(0.05, 0.0), 1e-6));
  EXPECT_NEAR(in.trail[0].model[0], 0.1, 1e-6);
  EXPECT_LT(translation(in.trail[0]).z(), 0.002);
}

TEST(Frame, FarTrailIsWidenedToStayVisible) {
  Scene s = two_cubes();
  s.path = {{30, 0, 0}, {30.1, 0, 0}};
  const double near_width = make_instances(s, 0.0).trail[0].model[5];
  const double far_width = make_instances(s, 0.004).trail[0].model[5];
  EXPECT_NEAR(near_width, s.path_width, 1e-6);
  EXPECT_GT(far_width, 0.004 * 25.0);  // about 30 m away
}

TEST(Frame, TheShadowPatchHoldsEveryCubesShadow) {
  const Scene s = two_cubes();
  const LightView light = light_view(s, 512);
  EXPECT_TRUE(light.casts);
  EXPECT_TRUE(light.to_sun.isApprox(-s.light_direction.normalized()));
  const core::Vec3 travel = s.light_direction.normalized();
  for (const auto& c : s.cubes) {
    // the shadow of the cube's centre on the ground lies inside the patch and the map
    const core::Vec3 shadow = c.pose.position + travel * (-c.pose.position.z() / travel.z());
    const Eigen::Vector4d q = light.view_projection * Eigen::Vector4d(shadow.x(), shadow.y(), 0.0, 1.0);
    EXPECT_LT(std::abs(q.x()), 1.0);
    EXPECT_LT(std::abs(q.y()), 1.0);
    EXPECT_LT(std::abs(q.z()), 1.0) << "within the depth range";
    // inside the parallelogram patch[0], patch[1], patch[3], patch[2]
    const Eigen::Vector2d p = shadow.head<2>();
    const std::array<Eigen::Vector2d, 4> ring = {light.patch[0], light.patch[1], light.patch[3], light.patch[2]};
    double sign = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = ring[(i + 1) % 4] - ring[i];
      const Eigen::Vector2d d = p - ring[i];
      const double cross = e.x() * d.y() - e.y() * d.x();
      if (sign == 0.0) sign = cross;
      EXPECT_GT(cross * sign, 0.0) << "edge " << i;
    }
  }
  EXPECT_GT(light.texel, 0.0);
  EXPECT_FALSE(light_view(Scene{}, 512).casts);
}

TEST(Frame, TheRobotRectangleHoldsEveryCorner) {
  const Scene s = two_cubes();
  const int w = 320, h = 240;
  const Eigen::Matrix4d vp = projection_matrix(s.camera, double(w) / h) * view_matrix(s.camera);
  const PixelRect rect = robot_pixels(s, vp, w, h);
  ASSERT_FALSE(rect.empty());
  EXPECT_LT(rect.width(), w) << "only part of the picture";
  for (const auto& c : s.cubes)
    for (int i = 0; i < 8; ++i) {
      const core::Vec3 corner = c.pose.apply(core::Vec3(i & 1 ? 0.03 : -0.03, i & 2 ? 0.03 : -0.03, i & 4 ? 0.03 : -0.03));
      const auto p = project(s.camera, w, h, corner);
      ASSERT_TRUE(p);
      // project() counts y from the top, the rectangle from the bottom
      EXPECT_GE(p->x(), rect.x0);
      EXPECT_LE(p->x(), rect.x1);
      EXPECT_GE(h - p->y(), rect.y0);
      EXPECT_LE(h - p->y(), rect.y1);
    }
  // a cube behind the camera: the whole picture
  Scene behind = s;
  behind.cubes.push_back({core::Pose{core::Mat3::Identity(), s.camera.eye + (s.camera.eye - s.camera.target)}, 0.06, {}});
  const PixelRect all = robot_pixels(behind, vp, w, h);
  EXPECT_EQ(all.width(), w);
  EXPECT_EQ(all.height(), h);
  EXPECT_TRUE(robot_pixels(Scene{}, vp, w, h).empty());
}

}  // namespace
}  // namespace adam::render::detail
