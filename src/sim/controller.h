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
/// settling; during settling (tau < 0) the target is theta0.
double target_angle(const HingeControl& c, double tau);

/// Powered: T = alpha (theta_target - theta) - beta omega, clamped to +-torque_limit.
double powered_torque(double target, double angle, double rate, const Settings& s);

/// Elastic: T = -k (theta - theta0) - c omega.
double elastic_torque(double rest, double angle, double rate, const Settings& s);

/// The same laws as ODE's hinge motor sees them. A motor with target velocity v, force
/// limit F and CFM 1/d applies the torque d (v - omega') clamped to +-F, with omega' the
/// velocity at the end of the step. So beta (theta_t - theta)·alpha/beta - beta omega' is
/// the PD law with its damping taken implicitly: stable for the small inertias of single
/// cubes, where an explicit damper of the same beta oscillates. `torque` is an explicit
/// part added on top (the spring of an elastic hinge without damping).
struct MotorCommand {
  double velocity = 0.0;    ///< rad/s
  double max_torque = 0.0;  ///< N·m
  double torque = 0.0;      ///< N·m, applied explicitly
};

/// The powered motor's target velocity is also held within +-speed_limit, as a servo's
/// top speed: far from its target a hinge turns at that speed instead of snapping there
/// in one step (and through its stop, which ODE only checks at the start of a step).
MotorCommand powered_motor(double target, double angle, const Settings& s);
MotorCommand elastic_motor(double rest, double angle, double rate, const Settings& s);

}  // namespace adam::sim
