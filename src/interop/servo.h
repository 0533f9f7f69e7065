#pragma once
// A powered hinge's servo as a MuJoCo actuator: the one place that maps Adam's servo
// model (sim/controller.h) onto MuJoCo's, used by the MJCF exporter and by controllers
// that drive an exported robot.
//
// Adam's servo is the PD law T = alpha (theta_target - theta) - beta omega inside the
// torque-speed line of a DC motor: T = clamp(T_pd, lo(omega), hi(omega)) with
// hi = clamp(T_s (1 - omega/w0), -T_s, T_s), lo = clamp(-T_s (1 + omega/w0), -T_s, T_s)
// (sim::powered_torque). A MuJoCo <general> actuator with gain kp, bias (0, -kp, -kv) and
// a force range of +-T_s applies clamp(kp (ctrl - q) - kv qdot, -T_s, T_s): Adam's torque
// when ctrl is servo_ctrl(target, angle, rate). When beta = T_s/w0 (a DC motor's
// back-EMF, the defaults) ctrl = angle + clamp(target - angle, +-T_s/alpha) gives the
// same torque at every rate, so MuJoCo can take the damping implicitly as ODE does.

#include "sim/settings.h"

namespace adam::interop {

struct ServoActuator {
  double kp = 0.0;           ///< N·m/rad, gain on ctrl - angle (motor_stiffness)
  double kv = 0.0;           ///< N·m·s/rad, on the hinge's rate (motor_damping)
  double force_limit = 0.0;  ///< N·m, T_s: the torque is clamped to +-force_limit (torque_limit)
  double speed_limit = 0.0;  ///< rad/s, w0: the no-load speed, where the torque falls to 0 (speed_limit)
};

/// The actuator of every powered hinge under `settings`.
ServoActuator servo_actuator(const sim::Settings& settings);

/// The ctrl (rad) that makes the actuator of a hinge at `angle` (rad) turning at `rate`
/// (rad/s) apply the torque Adam's servo applies for `target` (rad).
double servo_ctrl(const ServoActuator& servo, double target, double angle, double rate);

}  // namespace adam::interop
