#include "runs/sim_evaluator.h"

#include "sim/episode.h"

namespace adam::runs {

evo::EvaluateOne sim_evaluator(const sim::Settings& settings) {
  return [settings](const robot::Robot& robot) {
    const sim::EpisodeResult r = sim::simulate(robot, settings);
    return evo::Evaluation{r.fitness, r.reason};
  };
}

}  // namespace adam::runs
