#include "runs/sim_evaluator.h"

#include <algorithm>

#include "core/bytes.h"
#include "robot/codec.h"
#include "sim/episode.h"
#include "sim/verify.h"

namespace adam::runs {

std::uint64_t robot_key(const robot::Robot& robot) {
  robot::Robot unnamed = robot;
  unnamed.name.clear();
  return core::fnv1a64(robot::encode_robot(unnamed));
}

std::vector<sim::Condition> robust_conditions(const robot::Robot& robot, int evaluations) {
  std::vector<sim::Condition> out{sim::Condition{}};
  const std::uint64_t key = evaluations > 1 ? robot_key(robot) : 0;
  for (int k = 1; k < evaluations; ++k) out.push_back(sim::perturbed_condition(key, k));
  // the first perturbed episode under the exact solver, which has no constraint order
  // to draw, where the robot is small enough for it
  if (evaluations > 1 && sim::exact_solver_takes(robot)) {
    out[1].exact_solver = true;
    out[1].solver_seed = 0;
  }
  return out;
}

namespace {
// one episode: its distance, or its failure named by the condition
evo::Evaluation episode(const robot::Robot& robot, const sim::Settings& settings, const sim::Condition& c) {
  const sim::EpisodeResult r = sim::simulate(robot, settings, c);
  if (r.reason.empty()) return {r.fitness, ""};
  const std::string name = sim::condition_name(c);
  return {0.0, name == "nominal" ? r.reason : r.reason + " (under " + name + ")"};
}
}  // namespace

evo::EvaluateOne sim_evaluator(const sim::Settings& settings, int robust_evaluations) {
  return [settings, robust_evaluations](const robot::Robot& robot) {
    // a failed episode fails the robot (nothing is less than it), so the rest need not run
    std::vector<evo::Evaluation> each;
    for (const sim::Condition& c : robust_conditions(robot, robust_evaluations)) {
      each.push_back(episode(robot, settings, c));
      if (!each.back().failure.empty()) break;
    }
    return evo::least_of_parts(each);
  };
}

evo::EvaluationParts reference_evaluator(const sim::Settings& settings) {
  return {[](const robot::Robot& robot) { return static_cast<int>(sim::reference_conditions(robot).size()); },
          [settings](const robot::Robot& robot, int k) {
            return episode(robot, settings, sim::reference_conditions(robot).at(static_cast<std::size_t>(k)));
          }};
}

}  // namespace adam::runs
