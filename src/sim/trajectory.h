#pragma once
// Recorded motion of one episode at an even frame rate: the pose of every cube, the centre
// of mass, what every hinge does and which cubes touch the ground. Plain data with no ODE
// in it, so that the media, the report and the trajectory file can consume it.

#include <string>
#include <vector>

#include "core/math.h"

namespace adam::sim {

/// One hinge at one frame (powered and elastic modules; rigid modules have none).
struct HingeSample {
  double angle = 0.0;   ///< deg, actual angle theta_a (0 = straight)
  double target = 0.0;  ///< deg, the oscillator's theta (the initial angle for elastic hinges)
  double rate = 0.0;    ///< deg/s, omega_a
  double torque = 0.0;  ///< N·m applied by the motor or spring in the step that ended at this frame
  /// J, the hinge's positive work since the start of the episode: max(0, torque x rate)
  /// summed over every physics step, not only the recorded ones, so that work and power
  /// are exact whatever the frame rate
  double positive_work = 0.0;
};

struct TrajectoryFrame {
  double time = 0.0;              ///< s since the start of the episode (settling included)
  std::vector<core::Pose> cubes;  ///< (2*nmodule) cube centres: A of module i at 2i, B at 2i+1
  core::Vec3 com = core::Vec3::Zero();  ///< m, centre of mass
  std::vector<HingeSample> hinges;      ///< (nhinge) in the order of Trajectory::hinge_modules
  std::vector<int> ground_contacts;     ///< cubes touching the ground at this frame, ascending
  double penetration = 0.0;             ///< m, deepest any cube is in the ground at this frame
};

struct Trajectory {
  /// frames per second of simulated time; frame k is at k / fps. The recorder keeps a
  /// frame every n physics steps, so this is 1 / (n dt), which may differ from the rate
  /// asked for (sim::recorded_fps)
  double fps = 30.0;
  double settle = 1.0;   ///< s; frames before this time belong to the settling phase
  double edge = 0.06;    ///< m, cube edge
  double dt = 0.005;     ///< s, physics step the episode ran with
  double gravity = 9.81;  ///< m/s^2, of the episode
  double total_mass = 0.0;             ///< kg
  std::vector<std::string> modules;    ///< (nmodule) module paths ("front_left.hip", or m0, m1, ...)
  std::vector<int> hinge_modules;      ///< (nhinge) the module of each hinge, ascending
  std::vector<TrajectoryFrame> frames;
};

/// The path of module `module` (an index into the robot's modules): Trajectory::modules,
/// or "m<index>" where the trajectory names no modules.
inline std::string module_path(const Trajectory& t, std::size_t module) {
  return module < t.modules.size() ? t.modules[module] : "m" + std::to_string(module);
}

}  // namespace adam::sim
