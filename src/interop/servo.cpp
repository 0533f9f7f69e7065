#include "interop/servo.h"

#include <algorithm>

#include "sim/controller.h"

namespace adam::interop {

ServoActuator servo_actuator(const sim::Settings& settings) {
  return {settings.motor_stiffness, settings.motor_damping, settings.torque_limit, settings.speed_limit};
}

double servo_ctrl(const ServoActuator& servo, double target, double angle, double rate) {
  if (servo.kp <= 0) return target;
  sim::Settings s;
  s.motor_stiffness = servo.kp;
  s.motor_damping = servo.kv;
  s.torque_limit = servo.force_limit;
  s.speed_limit = servo.speed_limit;
  // kp (ctrl - angle) - kv rate is the servo's torque; it lies within +-T_s, so the
  // actuator's force range leaves it as it is
  const double torque = sim::powered_torque(target, angle, rate, s);
  return angle + (torque + servo.kv * rate) / servo.kp;
}

}  // namespace adam::interop
