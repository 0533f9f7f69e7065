// The servo mapping follows Adam's servo model: the exported actuator, fed servo_ctrl,
// applies the torque Adam's servo applies, torque-speed line included.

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

TEST(Servo, TheActuatorAppliesAdamsServoTorque) {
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
    const double adam = sim::powered_torque(target, angle, rate, s);
    const ServoActuator a = servo_actuator(s);
    const double mujoco = actuator_torque(a, servo_ctrl(a, target, angle, rate), angle, rate);
    ASSERT_NEAR(mujoco, adam, 1e-9 * std::max(1.0, std::abs(s.motor_damping * rate) + s.torque_limit)) << "draw " << i;
  }
}

// the torque-speed line: full torque at stall, none at the no-load speed
TEST(Servo, TheActuatorFollowsTheTorqueSpeedLine) {
  const sim::Settings s;
  const ServoActuator a = servo_actuator(s);
  const double far = 1.0;  // rad of error: far beyond the 5.7 deg of full torque
  EXPECT_NEAR(actuator_torque(a, servo_ctrl(a, far, 0.0, 0.0), 0.0, 0.0), s.torque_limit, 1e-12);
  EXPECT_NEAR(actuator_torque(a, servo_ctrl(a, far, 0.0, s.speed_limit / 2), 0.0, s.speed_limit / 2),
              s.torque_limit / 2, 1e-12);
  EXPECT_NEAR(actuator_torque(a, servo_ctrl(a, far, 0.0, s.speed_limit), 0.0, s.speed_limit), 0.0, 1e-12);
  EXPECT_NEAR(actuator_torque(a, servo_ctrl(a, -far, 0.0, 0.0), 0.0, 0.0), -s.torque_limit, 1e-12);
}

// with beta = T_s / w0 (the defaults) a ctrl that does not depend on the rate gives the
// same torque: the target brought within T_s / alpha of the angle, so MuJoCo can take the
// damping implicitly
TEST(Servo, AtTheDefaultsTheTargetWithinTheFullTorqueErrorIsEnough) {
  const sim::Settings s;
  ASSERT_NEAR(s.motor_damping, s.torque_limit / s.speed_limit, 0.002);
  sim::Settings exact = s;
  exact.motor_damping = s.torque_limit / s.speed_limit;
  const ServoActuator a = servo_actuator(exact);
  const double lead = a.force_limit / a.kp;  // 0.1 rad at 15 N·m/rad and 1.5 N·m
  core::Rng rng(6);
  for (int i = 0; i < 10000; ++i) {
    const double target = rng.uniform(-1.6, 1.6);
    const double angle = rng.uniform(-1.6, 1.6);
    const double rate = rng.uniform(-15, 15);
    const double ctrl = angle + std::clamp(target - angle, -lead, lead);
    ASSERT_NEAR(actuator_torque(a, ctrl, angle, rate), sim::powered_torque(target, angle, rate, exact), 1e-12)
        << "draw " << i;
  }
}

}  // namespace
}  // namespace adam::interop
