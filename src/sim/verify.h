#pragma once
// Verification: a robot simulated again under reference physics (ODE's exact solver where
// the robot is small enough, a quarter of the step, other solver seeds, friction 10 %
// lower and higher, another heading) and its distance under each compared with the
// nominal one. A distance that belongs to the robot survives them all; one that lives in
// the nominal solver's numerics does not.

#include <string>
#include <vector>

#include "robot/robot.h"
#include "sim/condition.h"
#include "sim/episode.h"
#include "sim/settings.h"

namespace adam::sim {

/// A robot is robust when every condition's distance is within this factor of the
/// nominal one, either way.
inline constexpr double kRobustRatio = 0.75;
/// m: distances closer than this to the nominal one agree whatever their ratio (a robot
/// that barely moves has no meaningful ratio).
inline constexpr double kAgreeDistance = 0.02;
/// The exact solver's cost grows with the cube of the constraint rows; above this many
/// bodies it is left out.
inline constexpr int kExactMaxBodies = 12;

/// Whether `robot` is small enough for the exact solver (at most kExactMaxBodies bodies).
bool exact_solver_takes(const robot::Robot& robot);

/// The reference conditions for `robot`, in the order verify() runs them.
std::vector<Condition> reference_conditions(const robot::Robot& robot);

struct ConditionResult {
  Condition condition;
  std::string name;       ///< condition_name(condition)
  double distance = 0.0;  ///< m, its fitness (0 when the episode stopped early)
  double ratio = 0.0;     ///< distance / the nominal distance (0 when that is 0)
  Stop stop = Stop::completed;
  std::string reason;     ///< why the episode stopped early; empty when it completed
  bool agrees = true;     ///< within kRobustRatio either way, or within kAgreeDistance
};

struct Verification {
  double nominal = 0.0;  ///< m, fitness under the nominal condition
  Stop nominal_stop = Stop::completed;
  std::vector<ConditionResult> conditions;
  /// min over the conditions of min(ratio, 1/ratio): 1 when all agree exactly, 0 when one
  /// stopped or did not move
  double worst_ratio = 1.0;
  /// every condition agrees (one within kAgreeDistance of the nominal distance does,
  /// whatever its ratio)
  bool robust = true;
  std::string broken_by;  ///< the name of the worst condition that disagrees; empty when robust
  std::string worst_condition;  ///< the name of the condition with the worst ratio (the first of equals)
};

/// Simulates `robot` (which must be valid) under Condition{} and every reference condition.
/// `names` are the module paths the reasons name (as for simulate()).
Verification verify(const robot::Robot& robot, const Settings& settings,
                    const std::vector<std::string>* names = nullptr);

/// "robust" or "fragile".
const char* verdict_name(const Verification& v);

}  // namespace adam::sim
