#include "sim/controller.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace adam::sim {

double target_angle(const HingeControl& c, double tau) {
  if (tau < 0) return c.rest;
  const double target = c.rest + c.amplitude * std::sin(2.0 * core::kPi * c.frequency * tau + c.phase);
  return std::clamp(target, -core::kPi / 2, core::kPi / 2);
}

TorqueRange servo_range(double rate, const Settings& s) {
  const double ts = s.torque_limit;
  const double w = rate / s.speed_limit;
  return {std::clamp(-ts * (1.0 + w), -ts, ts), std::clamp(ts * (1.0 - w), -ts, ts)};
}

double powered_torque(double target, double angle, double rate, const Settings& s) {
  const TorqueRange r = servo_range(rate, s);
  return std::clamp(s.motor_stiffness * (target - angle) - s.motor_damping * rate, r.lo, r.hi);
}

double elastic_torque(double rest, double angle, double rate, const Settings& s) {
  return -s.elastic_stiffness * (angle - rest) - s.elastic_damping * rate;
}

MotorCommand powered_motor(double target, double angle, double rate, const Settings& s) {
  const double pd = s.motor_stiffness * (target - angle) - s.motor_damping * rate;
  const TorqueRange r = servo_range(rate, s);
  const double line = s.torque_limit / s.speed_limit;
  if (pd > r.hi) return {s.speed_limit, line, s.torque_limit, 0.0};
  if (pd < r.lo) return {-s.speed_limit, line, s.torque_limit, 0.0};
  return {s.motor_stiffness / s.motor_damping * (target - angle), s.motor_damping, s.torque_limit, 0.0};
}

MotorCommand elastic_motor(double rest, double angle, double rate, const Settings& s) {
  if (s.elastic_damping <= 0) return {0.0, 0.0, 0.0, elastic_torque(rest, angle, rate, s)};
  // no force limit: a spring pulls as hard as it is stretched
  return {-s.elastic_stiffness / s.elastic_damping * (angle - rest), s.elastic_damping, 1e9, 0.0};
}

bool motor_on(const MotorCommand& c) { return c.gain > 0 && c.max_torque > 0; }

double applied_torque(const MotorCommand& c, double rate_after) {
  const double motor = motor_on(c) ? std::clamp(c.gain * (c.velocity - rate_after), -c.max_torque, c.max_torque) : 0.0;
  return motor + c.torque;
}

}  // namespace adam::sim
