#pragma once
// A powered hinge's servo as a MuJoCo actuator: the one place that maps Adam's servo
// model (sim/controller.h) onto MuJoCo's, used by the MJCF exporter and by controllers
// that drive an exported robot.
//
// Adam's servo is the PD law T = alpha (theta_target - theta) - beta omega, clamped to
// +-torque_limit, run as a motor whose commanded rate alpha/beta (theta_target - theta)
// is held within +-speed_limit (sim::powered_motor). A MuJoCo <general> actuator with gain
// kp, bias (0, -kp, -kv) and a force range of +-force_limit applies
// clamp(kp (ctrl - q) - kv qdot): the same law when ctrl is the target brought within
// speed_limit kv/kp of the angle (servo_ctrl).

#include "sim/settings.h"

namespace adam::interop {

struct ServoActuator {
  double kp = 0.0;           ///< N·m/rad, gain on ctrl - angle
  double kv = 0.0;           ///< N·m·s/rad, on the hinge's rate
  double force_limit = 0.0;  ///< N·m, the torque is clamped to +-force_limit
  double speed_limit = 0.0;  ///< rad/s, largest commanded rate kp/kv (ctrl - angle)
};

/// The actuator of every powered hinge under `settings`.
ServoActuator servo_actuator(const sim::Settings& settings);

/// The ctrl (rad) that makes the actuator of a hinge at `angle` (rad) follow `target` (rad)
/// as Adam's servo does.
double servo_ctrl(const ServoActuator& servo, double target, double angle);

}  // namespace adam::interop
