#include "sim/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/detail/body_plan.h"

namespace adam::sim {
namespace {

TEST(Controller, TargetHoldsDuringSettlingThenOscillates) {
  const HingeControl c{robot::Kind::powered, 0.1, 0.5, 2.0, core::kPi / 2};
  EXPECT_EQ(target_angle(c, -0.3), 0.1);
  EXPECT_NEAR(target_angle(c, 0.0), 0.6, 1e-15);
  EXPECT_NEAR(target_angle(c, 0.25), 0.1 - 0.5, 1e-12);
}

TEST(Controller, PoweredTorqueIsClampedPd) {
  Settings s;
  s.motor_stiffness = 2;
  s.motor_damping = 0.1;
  s.torque_limit = 1;
  EXPECT_DOUBLE_EQ(powered_torque(0.3, 0.1, 1.0, s), 2 * 0.2 - 0.1);
  EXPECT_DOUBLE_EQ(powered_torque(3, 0, 0, s), 1.0);
  EXPECT_DOUBLE_EQ(powered_torque(-3, 0, 0, s), -1.0);
}

TEST(Controller, MotorFormGivesTheSameTorqueAtTheSameVelocity) {
  // the motor applies d (v - omega); with omega the current rate it equals the PD law
  Settings s;
  const double target = 0.15, angle = 0.1, rate = 0.7;  // within the speed limit
  const MotorCommand m = powered_motor(target, angle, s);
  EXPECT_NEAR(s.motor_damping * (m.velocity - rate), powered_torque(target, angle, rate, s), 1e-12);
  EXPECT_EQ(m.max_torque, s.torque_limit);
  // far from the target the motor asks for no more than the top speed
  EXPECT_EQ(powered_motor(1.5, -1.5, s).velocity, s.speed_limit);
  EXPECT_EQ(powered_motor(-1.5, 1.5, s).velocity, -s.speed_limit);
  const MotorCommand e = elastic_motor(0.2, 0.5, -0.3, s);
  EXPECT_NEAR(s.elastic_damping * (e.velocity - (-0.3)), elastic_torque(0.2, 0.5, -0.3, s), 1e-12);
  s.elastic_damping = 0;
  EXPECT_DOUBLE_EQ(elastic_motor(0.2, 0.5, -0.3, s).torque, -s.elastic_stiffness * 0.3);
}

TEST(BodyPlan, RigidModulesAndAttachmentsMerge) {
  // powered root; a rigid child on cube B; a powered grandchild attached to it
  robot::Robot r;
  r.modules.resize(3);
  r.modules[0].kind = robot::Kind::powered;
  r.modules[1] = {robot::Kind::rigid, 0, 0, 1, 0, 0, 5, 0, 0};
  r.modules[2] = {robot::Kind::powered, 0, 0, 1, 0, 1, 5, 0, 0};
  const auto plan = detail::plan_bodies(r);
  // bodies: {0A}, {0B, 1A, 1B, 2A}, {2B}
  EXPECT_EQ(plan.nbody, 3);
  EXPECT_EQ(plan.cube_body, (std::vector<int>{0, 1, 1, 1, 1, 2}));
  ASSERT_EQ(plan.hinges.size(), 2u);
  EXPECT_EQ(plan.hinges[0].body_a, 0);
  EXPECT_EQ(plan.hinges[0].body_b, 1);
  EXPECT_EQ(plan.hinges[1].module, 2);
  EXPECT_EQ(plan.hinges[1].body_a, 1);
  EXPECT_EQ(plan.hinges[1].body_b, 2);
}

TEST(BodyPlan, ChildOnCubeAJoinsCubeA) {
  robot::Robot r;
  r.modules.resize(2);
  r.modules[0].kind = robot::Kind::powered;
  r.modules[1] = {robot::Kind::powered, 0, 0, 1, 0, 0, 1, 5, 0};  // on P1 of A, by its P5 (cube B)
  const auto plan = detail::plan_bodies(r);
  EXPECT_EQ(plan.cube_body, (std::vector<int>{0, 1, 2, 0}));
}

}  // namespace
}  // namespace adam::sim
