#include "sim/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/detail/body_plan.h"

namespace adam::sim {
namespace {

TEST(Controller, TargetHoldsDuringSettlingThenOscillates) {
  const HingeControl c{robot::Kind::powered, 0.1, 0.5, 2.0, core::kPi / 2};
  EXPECT_EQ(target_angle(c, -0.3), 0.1);
  EXPECT_NEAR(target_angle(c, 0.0), 0.6, 1e-15);
  EXPECT_NEAR(target_angle(c, 0.25), 0.1 - 0.5, 1e-12);
  // never past the stops
  const HingeControl far{robot::Kind::powered, 1.2, 1.0, 1.0, 0};
  EXPECT_EQ(target_angle(far, 0.25), core::kPi / 2);
  EXPECT_EQ(target_angle(far, 0.75), 1.2 - 1.0);
  EXPECT_EQ(target_angle({robot::Kind::powered, -1.2, 1.0, 1.0, 0}, 0.75), -core::kPi / 2);
}

TEST(Controller, ServoRangeIsTheTorqueSpeedLine) {
  Settings s;
  s.torque_limit = 1.5;
  s.speed_limit = 6;
  // at stall the full torque either way
  EXPECT_DOUBLE_EQ(servo_range(0, s).lo, -1.5);
  EXPECT_DOUBLE_EQ(servo_range(0, s).hi, 1.5);
  // turning forward: less and less forward torque, up to zero at the no-load speed;
  // braking keeps the full torque
  EXPECT_DOUBLE_EQ(servo_range(3, s).hi, 0.75);
  EXPECT_DOUBLE_EQ(servo_range(3, s).lo, -1.5);
  EXPECT_DOUBLE_EQ(servo_range(6, s).hi, 0.0);
  // driven past the no-load speed it can only brake, and never by more than the stall torque
  EXPECT_DOUBLE_EQ(servo_range(9, s).hi, -0.75);
  EXPECT_DOUBLE_EQ(servo_range(30, s).hi, -1.5);
  EXPECT_DOUBLE_EQ(servo_range(30, s).lo, -1.5);
  // the mirror image backwards
  EXPECT_DOUBLE_EQ(servo_range(-3, s).lo, -0.75);
  EXPECT_DOUBLE_EQ(servo_range(-3, s).hi, 1.5);
}

TEST(Controller, PoweredTorqueIsThePdLawInsideTheServoRange) {
  Settings s;
  s.motor_stiffness = 2;
  s.motor_damping = 0.1;
  s.torque_limit = 1;
  s.speed_limit = 10;
  EXPECT_DOUBLE_EQ(powered_torque(0.3, 0.1, 1.0, s), 2 * 0.2 - 0.1);
  EXPECT_DOUBLE_EQ(powered_torque(3, 0, 0, s), 1.0);   // the stall torque, not beta * speed_limit
  EXPECT_DOUBLE_EQ(powered_torque(-3, 0, 0, s), -1.0);
  // at half the no-load speed half the torque is left forward
  EXPECT_DOUBLE_EQ(powered_torque(3, 0, 5, s), 0.5);
  EXPECT_DOUBLE_EQ(powered_torque(-3, 0, -5, s), -0.5);
}

TEST(Controller, MotorFormGivesTheLawsTorqueAtTheSameRate) {
  // the motor applies clamp(gain (velocity - rate), +-max_torque); at the rate the step
  // starts with, that is the law
  Settings s;
  s.torque_limit = 1.5;
  s.speed_limit = 6;
  s.motor_stiffness = 15;
  s.motor_damping = 0.1;
  const auto motor_torque = [](const MotorCommand& m, double rate) {
    return std::clamp(m.gain * (m.velocity - rate), -m.max_torque, m.max_torque);
  };
  for (const double target : {-1.0, -0.05, 0.0, 0.02, 0.5, 1.4})
    for (const double rate : {-7.0, -3.0, -0.5, 0.0, 0.4, 2.0, 5.5, 8.0}) {
      SCOPED_TRACE(::testing::Message() << "target " << target << " rate " << rate);
      const MotorCommand m = powered_motor(target, 0.1, rate, s);
      EXPECT_EQ(m.max_torque, s.torque_limit);
      EXPECT_NEAR(motor_torque(m, rate), powered_torque(target, 0.1, rate, s), 1e-12);
    }
  // above the range the motor is the torque-speed line itself, implicit in the rate
  const MotorCommand line = powered_motor(1.5, 0, 0, s);
  EXPECT_EQ(line.velocity, s.speed_limit);
  EXPECT_DOUBLE_EQ(line.gain, s.torque_limit / s.speed_limit);
  EXPECT_EQ(powered_motor(-1.5, 0, 0, s).velocity, -s.speed_limit);
  // inside it, the PD law with its damping implicit
  const MotorCommand pd = powered_motor(0.11, 0.1, 0, s);
  EXPECT_DOUBLE_EQ(pd.gain, s.motor_damping);
  EXPECT_DOUBLE_EQ(pd.velocity, s.motor_stiffness / s.motor_damping * 0.01);
  const MotorCommand e = elastic_motor(0.2, 0.5, -0.3, s);
  EXPECT_NEAR(e.gain * (e.velocity - (-0.3)), elastic_torque(0.2, 0.5, -0.3, s), 1e-12);
  s.elastic_damping = 0;
  EXPECT_DOUBLE_EQ(elastic_motor(0.2, 0.5, -0.3, s).torque, -s.elastic_stiffness * 0.3);
  EXPECT_EQ(elastic_motor(0.2, 0.5, -0.3, s).gain, 0.0);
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
