#include "sim/controller.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace adam::sim {

double target_angle(const HingeControl& c, double tau) {
  if (tau < 0) return c.rest;
  return c.rest + c.amplitude * std::sin(2.0 * core::kPi * c.frequency * tau + c.phase);
}

double powered_torque(double target, double angle, double rate, const Settings& s) {
  const double t = s.motor_stiffness * (target - angle) - s.motor_damping * rate;
  return std::clamp(t, -s.torque_limit, s.torque_limit);
}

double elastic_torque(double rest, double angle, double rate, const Settings& s) {
  return -s.elastic_stiffness * (angle - rest) - s.elastic_damping * rate;
}

MotorCommand powered_motor(double target, double angle, const Settings& s) {
  const double v = s.motor_stiffness / s.motor_damping * (target - angle);
  return {std::clamp(v, -s.speed_limit, s.speed_limit), s.torque_limit, 0.0};
}

MotorCommand elastic_motor(double rest, double angle, double rate, const Settings& s) {
  if (s.elastic_damping <= 0) return {0.0, 0.0, elastic_torque(rest, angle, rate, s)};
  // no force limit: a spring pulls as hard as it is stretched
  return {-s.elastic_stiffness / s.elastic_damping * (angle - rest), 1e9, 0.0};
}

}  // namespace adam::sim
