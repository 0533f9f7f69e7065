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
// the least distance over `conditions`, or the first failure, named by its condition
evo::Evaluation least(const robot::Robot& robot, const sim::Settings& settings,
                      const std::vector<sim::Condition>& conditions) {
  evo::Evaluation worst;
  bool first = true;
  for (const sim::Condition& c : conditions) {
    const sim::EpisodeResult r = sim::simulate(robot, settings, c);
    // a failed episode fails the robot: nothing is less than it
    if (!r.reason.empty()) {
      const std::string name = sim::condition_name(c);
      const std::string where = name == "nominal" ? r.reason : r.reason + " (under " + name + ")";
      return evo::Evaluation{0.0, where};
    }
    if (first || r.fitness < worst.fitness) worst = evo::Evaluation{r.fitness, ""};
    first = false;
  }
  return worst;
}
}  // namespace

evo::EvaluateOne sim_evaluator(const sim::Settings& settings, int robust_evaluations) {
  return [settings, robust_evaluations](const robot::Robot& robot) {
    return least(robot, settings, robust_conditions(robot, robust_evaluations));
  };
}

evo::EvaluateOne reference_evaluator(const sim::Settings& settings) {
  return [settings](const robot::Robot& robot) { return least(robot, settings, sim::reference_conditions(robot)); };
}

}  // namespace adam::runs
