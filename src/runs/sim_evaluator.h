#pragma once
// Fitness by simulation: what the evolution's worker processes run for each robot.

#include <cstdint>
#include <vector>

#include "evo/evaluator.h"
#include "robot/robot.h"
#include "sim/condition.h"
#include "sim/settings.h"

namespace adam::runs {

/// The key a robot's perturbed conditions are drawn from: its content (modules, kinds,
/// attachments and control, not its name), so that a robot gets the same conditions in
/// every process and whichever child of whichever iteration it is.
std::uint64_t robot_key(const robot::Robot& robot);

/// The conditions of a robust evaluation with `evaluations` episodes: the nominal one,
/// then sim::perturbed_condition(robot_key(robot), k) for k = 1 … evaluations - 1; the
/// first of those under ODE's exact solver (and no solver seed) when the robot is small
/// enough for it (sim::exact_solver_takes).
std::vector<sim::Condition> robust_conditions(const robot::Robot& robot, int evaluations);

/// The least distance covered in the timed phase over robust_conditions(robot,
/// robust_evaluations); an episode that blew up scores 0 with its reason, and so does
/// the robot.
evo::EvaluateOne sim_evaluator(const sim::Settings& settings, int robust_evaluations = 1);

/// `adam verify`'s reference conditions (sim::reference_conditions) as one part each: what
/// evo::Evaluator::evaluate_reference runs for a robot of evo::Config::verify_top, the
/// least distance over them. An episode that blew up fails the robot, its reason naming
/// the condition.
evo::EvaluationParts reference_evaluator(const sim::Settings& settings);

}  // namespace adam::runs
