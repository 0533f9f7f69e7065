#pragma once
// The numbers of a recorded episode's timed phase that the robot dossier shows: footfalls
// (ground contact intervals and duty factor per cube), speed, mechanical work and power,
// cost of transport, contacts and penetration.

#include <vector>

#include "sim/trajectory.h"

namespace adam::sim {

struct ContactInterval {
  double start = 0.0;  ///< s since the start of the episode
  double end = 0.0;    ///< s, > start
};

struct CubeGait {
  std::vector<ContactInterval> contacts;  ///< the cube's ground contacts in the timed phase, in order
  double duty_factor = 0.0;               ///< fraction of the timed phase in contact, in [0, 1]
};

struct GaitStats {
  double seconds = 0.0;             ///< s, the timed phase covered by the frames
  double distance = 0.0;            ///< m, horizontal COM displacement over it
  double mean_speed = 0.0;          ///< m/s, distance / seconds
  /// m, the robot's length at the start of the timed phase: the largest horizontal distance
  /// between two cube centres plus the cube edge (a single cube is one edge long)
  double body_length = 0.0;
  double body_lengths_per_second = 0.0;
  double positive_work = 0.0;       ///< J, sum over hinges of the positive part of torque x rate, integrated
  double mean_power = 0.0;          ///< W, positive_work / seconds
  double cost_of_transport = 0.0;   ///< positive_work / (total mass * g * distance); 0 when that product is 0
  double contacts_per_second = 0.0; ///< touchdowns (a cube's contact starting) per second of the timed phase
  double max_penetration = 0.0;     ///< m, deepest any cube went into the ground in the timed phase
  std::vector<CubeGait> cubes;      ///< (ncube) A of module i at 2i, B at 2i+1
};

/// The numbers of `trajectory`'s timed phase (frames at or after its settle time). A
/// frame's contacts and hinge samples stand for the frame interval that ends at it (they
/// are those of the step that ended there), so the first timed frame only tells whether a
/// cube was already down when timing began (which is no touchdown), and a contact run from
/// frame i to frame j is the interval [t(i-1), t(j)]. Work is the exact per-step sum
/// HingeSample::positive_work where the trajectory has it (a hinge whose sum is 0 in every
/// frame is estimated), else max(0, torque x rate) times each frame interval. Fewer than
/// two timed frames give zeros.
GaitStats gait_stats(const Trajectory& trajectory);

}  // namespace adam::sim
