#pragma once
// The hinge control laws (the paper's oscillator and PD controller). Angles in radians,
// times in seconds.

#include "robot/module.h"
#include "sim/settings.h"

namespace adam::sim {

/// What drives one hinge, in SI units.
struct HingeControl {
  robot::Kind kind = robot::Kind::powered;
  double rest = 0.0;       ///< rad, initial angle theta0
  double amplitude = 0.0;  ///< rad
  double frequency = 0.0;  ///< Hz
  double phase = 0.0;      ///< rad
};

/// theta_target = theta0 + A sin(2 pi f tau + phi), with tau the time since the end of
/// settling, held within the hinge's range [-pi/2, pi/2]: a servo is never commanded past
/// its own stops. During settling (tau < 0) the target is theta0.
double target_angle(const HingeControl& c, double tau);

/// The torque range of the servo turning at `rate`: a DC motor's torque-speed line, full
/// torque_limit T_s at stall and nothing at the no-load speed_limit w0 in the direction of
/// motion; braking against the motion it gives up to T_s:
///   lo = clamp(-T_s (1 + w/w0), -T_s, T_s),  hi = clamp(T_s (1 - w/w0), -T_s, T_s).
struct TorqueRange {
  double lo = 0.0;  ///< N·m
  double hi = 0.0;  ///< N·m
};
TorqueRange servo_range(double rate, const Settings& s);

/// Powered: the PD law T = alpha (theta_target - theta) - beta omega inside the servo's
/// range, clamp(T, lo(omega), hi(omega)).
double powered_torque(double target, double angle, double rate, const Settings& s);

/// Elastic: T = -k (theta - theta0) - c omega.
double elastic_torque(double rest, double angle, double rate, const Settings& s);

/// A law as ODE's hinge motor runs it. A motor with target velocity v, force limit F and
/// constraint force mixing 1/g applies the torque clamp(g (v - omega'), -F, F), with omega'
/// the rate at the end of the step: a damper taken implicitly, stable for the small
/// inertias of single cubes, where an explicit damper of the same size oscillates.
/// `torque` is an explicit part added on top (the spring of an elastic hinge without
/// damping).
struct MotorCommand {
  double velocity = 0.0;    ///< rad/s, v
  double gain = 0.0;        ///< N·m·s/rad, g; 0 for none
  double max_torque = 0.0;  ///< N·m, F
  double torque = 0.0;      ///< N·m, applied explicitly
};

/// The powered law for one step. Where the PD torque at the current rate lies inside the
/// servo's range, the motor is the PD law with its damping implicit (v = alpha e / beta,
/// g = beta, e = theta_target - theta); above the range it is the torque-speed line
/// itself, T_s (1 - omega'/w0) (v = w0, g = T_s / w0), below it the mirrored line
/// (v = -w0); F = T_s in all three.
MotorCommand powered_motor(double target, double angle, double rate, const Settings& s);
MotorCommand elastic_motor(double rest, double angle, double rate, const Settings& s);

/// Whether the command uses the motor row at all (a gain and a force limit).
bool motor_on(const MotorCommand& c);

/// N·m, the torque the command applies in a step that ended at `rate_after` (omega'):
/// clamp(g (v - omega'), -F, F) when the motor is on, plus the explicit part.
double applied_torque(const MotorCommand& c, double rate_after);

}  // namespace adam::sim
