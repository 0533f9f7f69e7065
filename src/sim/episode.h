#pragma once
// One episode: a settling phase (motors hold the initial angles), then the timed phase.
// Fitness is the horizontal distance the centre of mass covers in the timed phase. A run
// that blows up (NaN, a body faster than 50 m/s or out of a 1 km box, a hinge far past
// its stops) stops with fitness 0 and the reason; it never crashes the process.

#include <string>
#include <vector>

#include "core/math.h"
#include "robot/robot.h"
#include "sim/condition.h"
#include "sim/settings.h"
#include "sim/trajectory.h"

namespace adam::sim {

enum class Stop { completed, not_finite, too_fast, escaped, past_stops };

struct EpisodeResult {
  double fitness = 0.0;      ///< m: distance when completed, else 0
  double distance = 0.0;     ///< m, horizontal COM displacement over the timed phase
  double seconds = 0.0;      ///< s of the timed phase simulated
  core::Vec3 start_com = core::Vec3::Zero();  ///< m, at the end of settling
  core::Vec3 final_com = core::Vec3::Zero();  ///< m, at the end (or where it stopped)
  double path_length = 0.0;  ///< m, horizontal length of the COM's path in the timed phase
  double mean_speed = 0.0;   ///< m/s, distance / seconds
  double max_height = 0.0;   ///< m, highest COM over the whole episode
  double max_sink = 0.0;     ///< m, deepest any cube went into the ground over the whole episode
  double max_stop_excess = 0.0;  ///< deg, farthest any hinge went past its +-90 degree stop
  long steps = 0;            ///< physics steps taken
  Stop stop = Stop::completed;
  std::string reason;        ///< why it stopped early; empty when completed
  int engine_messages = 0;   ///< warnings from ODE during the episode
  std::vector<std::string> engine_message_samples;  ///< the first few, verbatim
};

/// "completed", "not_finite", ... (stable names for logs and JSON).
const char* stop_name(Stop stop);

/// Frames to record, if any.
struct Recording {
  double fps = 30.0;  ///< frames per second of simulated time asked for, in (0, 1000]
};

/// Physics steps from one recorded frame to the next for `fps` at the step `dt`:
/// max(1, round(1 / (fps dt))), so that frames fall on an even grid.
long frame_stride(double fps, double dt);
/// The rate frames are recorded at when `fps` is asked for: 1 / (frame_stride(fps, dt) dt).
/// It is `fps` only where fps divides the physics rate 1 / dt, and never above that rate.
double recorded_fps(double fps, double dt);

/// Simulates `robot` (which must be valid) resting on the ground. When `record` is
/// given, `trajectory` receives, at recorded_fps(record->fps, dt) over the whole episode,
/// settling included, every cube's pose, the COM, every hinge's sample and the cubes on
/// the ground. `names` are the module paths (script::Loaded::paths) that stop reasons and
/// Trajectory::modules use; without them, or when their count is not the robot's, the
/// modules are m0, m1, ...
EpisodeResult simulate(const robot::Robot& robot, const Settings& settings, const Recording* record = nullptr,
                       Trajectory* trajectory = nullptr, const std::vector<std::string>* names = nullptr);

/// The same under `condition` (which must pass check()): the nominal condition gives
/// exactly the episode above.
EpisodeResult simulate(const robot::Robot& robot, const Settings& settings, const Condition& condition,
                       const Recording* record = nullptr, Trajectory* trajectory = nullptr,
                       const std::vector<std::string>* names = nullptr);

}  // namespace adam::sim
