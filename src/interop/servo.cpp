#include "interop/servo.h"

#include <algorithm>

namespace adam::interop {

ServoActuator servo_actuator(const sim::Settings& settings) {
  return {settings.motor_stiffness, settings.motor_damping, settings.torque_limit, settings.speed_limit};
}

double servo_ctrl(const ServoActuator& servo, double target, double angle) {
  // kv times the commanded rate is kp (ctrl - angle), so the rate limit is a limit on
  // how far ctrl may lead the angle
  if (servo.kp <= 0) return target;
  const double lead = servo.speed_limit * servo.kv / servo.kp;
  return angle + std::clamp(target - angle, -lead, lead);
}

}  // namespace adam::interop
