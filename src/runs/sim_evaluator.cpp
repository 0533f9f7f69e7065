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

// an episode per condition of `conditions_of(robot)`, one part each
template <class Conditions>
evo::EvaluationParts episodes(const sim::Settings& settings, Conditions conditions_of) {
  return {[conditions_of](const robot::Robot& robot) { return static_cast<int>(conditions_of(robot).size()); },
          [settings, conditions_of](const robot::Robot& robot, int k) {
            return episode(robot, settings, conditions_of(robot).at(static_cast<std::size_t>(k)));
          }};
}
}  // namespace

evo::EvaluateOne sim_evaluator(const sim::Settings& settings, int robust_evaluations) {
  // in one process: a failed episode fails the robot, so the rest need not run
  const evo::EvaluationParts parts =
      episodes(settings, [robust_evaluations](const robot::Robot& r) { return robust_conditions(r, robust_evaluations); });
  return [parts](const robot::Robot& robot) { return evo::evaluate_parts(parts, robot); };
}

evo::EvaluationParts reference_evaluator(const sim::Settings& settings) {
  return episodes(settings, [](const robot::Robot& r) { return sim::reference_conditions(r); });
}

}  // namespace adam::runs
