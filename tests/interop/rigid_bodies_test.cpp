// sim::rigid_bodies against the ODE world the physics builds: the same bodies, centres,
// masses, inertia tensors, cube offsets and hinges.

#include "sim/rigid_bodies.h"

#include <gtest/gtest.h>

#include "sim/detail/world.h"
#include "test_robots.h"

namespace adam::sim {
namespace {

using testing::TestRobot;

core::Mat3 ode_inertia(const dMass& m) {
  core::Mat3 i;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) i(r, c) = m.I[4 * r + c];
  return i;
}

core::Vec3 vec(const dVector3 v) { return {v[0], v[1], v[2]}; }

void expect_same_as_ode(const TestRobot& t, const Settings& settings) {
  SCOPED_TRACE(t.label);
  const robot::Geometry geometry{settings.cube_size, settings.cube_mass};
  const robot::Assembly assembly = robot::assemble(t.robot, geometry);
  const RigidBodies rb = rigid_bodies(t.robot, assembly, geometry);
  const detail::World world(t.robot, assembly, settings);

  ASSERT_EQ(static_cast<int>(rb.bodies.size()), world.nbody());
  double total = 0;
  for (int b = 0; b < world.nbody(); ++b) {
    dMass m;
    dBodyGetMass(world.body(b), &m);
    const RigidBody& body = rb.bodies[static_cast<std::size_t>(b)];
    EXPECT_NEAR(body.mass, m.mass, 1e-9 * m.mass) << "body " << b;
    EXPECT_LE(testing::relative_error(body.inertia, ode_inertia(m)), 1e-9) << "body " << b;
    EXPECT_LE((body.centre - vec(dBodyGetPosition(world.body(b)))).norm(), 1e-12) << "body " << b;
    total += m.mass;
  }
  EXPECT_NEAR(rb.total_mass, total, 1e-9 * total);

  // cube poses through the offsets, as the world poses them
  const auto poses = world.cube_poses();
  for (std::size_t c = 0; c < poses.size(); ++c) {
    const RigidBody& body = rb.bodies[static_cast<std::size_t>(rb.cube_body[c])];
    EXPECT_LE((body.centre + rb.cube_offset[c].position - poses[c].position).norm(), 1e-12) << "cube " << c;
    EXPECT_LE((rb.cube_offset[c].rotation - poses[c].rotation).cwiseAbs().maxCoeff(), 1e-12) << "cube " << c;
  }

  // ODE's hinge: body 1 holds B, the angle grows as B turns about the axis
  ASSERT_EQ(rb.hinges.size(), world.hinges().size());
  for (std::size_t j = 0; j < rb.hinges.size(); ++j) {
    const RigidHinge& h = rb.hinges[j];
    const dJointID joint = world.hinges()[j].joint;
    EXPECT_EQ(h.module, world.hinges()[j].module);
    EXPECT_EQ(dJointGetBody(joint, 0), world.body(h.body_b));
    EXPECT_EQ(dJointGetBody(joint, 1), world.body(h.body_a));
    dVector3 anchor, axis;
    dJointGetHingeAnchor(joint, anchor);
    dJointGetHingeAxis(joint, axis);
    EXPECT_LE((h.anchor - vec(anchor)).norm(), 1e-12) << "hinge " << j;
    EXPECT_LE((h.axis - vec(axis)).norm(), 1e-12) << "hinge " << j;
  }
}

TEST(RigidBodies, TheExamplesAreTheOdeWorldsBodies) {
  const auto robots = testing::example_robots();
  ASSERT_GE(robots.size(), 5u);
  for (const auto& t : robots) expect_same_as_ode(t, Settings{});
}

TEST(RigidBodies, RandomRobotsAreTheOdeWorldsBodies) {
  for (const auto& t : testing::random_robots(300, 11)) expect_same_as_ode(t, Settings{});
}

TEST(RigidBodies, OtherCubeSizesAndMasses) {
  Settings s;
  s.cube_size = 0.1;
  s.cube_mass = 0.7;
  const robot::Geometry g{s.cube_size, s.cube_mass};
  for (const auto& t : testing::example_robots(g)) expect_same_as_ode(t, s);
  for (const auto& t : testing::random_robots(50, 12, g)) expect_same_as_ode(t, s);
}

TEST(RigidBodies, RigidModulesAreMergedAndEachHingeJoinsTwoBodies) {
  const auto robots = testing::example_robots();
  for (const auto& t : robots) {
    const robot::Geometry g;
    const RigidBodies rb = rigid_bodies(t.robot, robot::assemble(t.robot, g), g);
    int hinges = 0;
    for (const auto& m : t.robot.modules) hinges += m.kind != robot::Kind::rigid;
    EXPECT_EQ(static_cast<int>(rb.hinges.size()), hinges) << t.label;
    // a tree: one body more than hinges
    EXPECT_EQ(rb.bodies.size(), rb.hinges.size() + 1) << t.label;
    for (const auto& h : rb.hinges) EXPECT_NE(h.body_a, h.body_b) << t.label;
  }
}

}  // namespace
}  // namespace adam::sim
