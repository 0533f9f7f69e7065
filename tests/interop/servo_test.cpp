// The servo mapping follows Adam's servo model: the exported actuator, fed servo_ctrl,
// applies the torque Adam's motor applies.

#include "interop/servo.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/rng.h"
#include "sim/controller.h"

namespace adam::interop {
namespace {

// what the exported <general> actuator applies: clamp(kp (ctrl - q) - kv qdot)
double actuator_torque(const ServoActuator& s, double ctrl, double angle, double rate) {
  return std::clamp(s.kp * (ctrl - angle) - s.kv * rate, -s.force_limit, s.force_limit);
}

TEST(Servo, GainsAndLimitsAreTheSettings) {
  sim::Settings s;
  s.motor_stiffness = 7;
  s.motor_damping = 0.2;
  s.torque_limit = 3;
  s.speed_limit = 12;
  const ServoActuator a = servo_actuator(s);
  EXPECT_EQ(a.kp, 7);
  EXPECT_EQ(a.kv, 0.2);
  EXPECT_EQ(a.force_limit, 3);
  EXPECT_EQ(a.speed_limit, 12);
}

// Adam's motor applies kv (v - rate) clamped to its force limit, v its commanded rate
TEST(Servo, TheActuatorAppliesAdamsMotorTorque) {
  core::Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    sim::Settings s;
    s.motor_stiffness = rng.uniform(0.1, 100);
    s.motor_damping = rng.uniform(0.001, 10);
    s.torque_limit = rng.uniform(0, 100);
    s.speed_limit = rng.uniform(0.1, 1000);
    const double target = rng.uniform(-3, 3);
    const double angle = rng.uniform(-1.6, 1.6);
    const double rate = rng.uniform(-30, 30);
    const sim::MotorCommand m = sim::powered_motor(target, angle, s);
    const double adam = std::clamp(s.motor_damping * (m.velocity - rate), -m.max_torque, m.max_torque) + m.torque;
    const ServoActuator a = servo_actuator(s);
    const double mujoco = actuator_torque(a, servo_ctrl(a, target, angle), angle, rate);
    ASSERT_NEAR(mujoco, adam, 1e-9 * std::max(1.0, std::abs(adam))) << "draw " << i;
  }
}

TEST(Servo, WithinTheSpeedLimitTheCtrlIsTheTarget) {
  const ServoActuator a = servo_actuator(sim::Settings{});
  // the default gains command 100 rad/s per radian of error, 20 rad/s at most
  EXPECT_DOUBLE_EQ(servo_ctrl(a, 0.1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(servo_ctrl(a, 1.0, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(servo_ctrl(a, -1.0, 0.5), 0.3);
}

}  // namespace
}  // namespace adam::interop
