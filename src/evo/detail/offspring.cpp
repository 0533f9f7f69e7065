#include "evo/detail/offspring.h"

#include "evo/detail/crossover.h"
#include "evo/detail/mutation.h"
#include "evo/detail/streams.h"
#include "evo/random_robot.h"
#include "robot/validate.h"

namespace adam::evo {

Child make_child(const std::vector<Individual>& population, const Ranking& ranking, const Config& config,
                 std::uint64_t run_seed, int iteration, int index) {
  core::Rng pick = stream(run_seed, iteration, index, Purpose::parents);
  core::Rng cross = stream(run_seed, iteration, index, Purpose::crossover);
  core::Rng mut = stream(run_seed, iteration, index, Purpose::mutation);

  Child child;
  const Individual& mother = population[static_cast<std::size_t>(select_parent(ranking, pick))];
  const bool crossed = cross.chance(config.crossover_rate);
  if (crossed) {
    const Individual& father = population[static_cast<std::size_t>(select_parent(ranking, pick))];
    child.robot = crossover(mother.robot, father.robot, cross, config.geometry).child;
    child.parents = {mother.id, father.id};
  } else {
    child.robot = mother.robot;
    child.parents = {mother.id};
  }
  const robot::Robot before = child.robot;
  mutate(child.robot, mut, config);
  const bool mutated = !robot::identical(before, child.robot);
  child.op = !crossed ? Operator::mutation : mutated ? Operator::crossover_mutation : Operator::crossover;
  child.body_born = robot::same_body(mother.robot, child.robot) ? mother.body_born : iteration;

  if (!robot::is_valid(child.robot, config.geometry, robot::Limits{config.max_modules})) {
    core::Rng fresh = stream(run_seed, iteration, index, Purpose::invalid_replacement);
    child.robot = random_robot(fresh, config);
    child.parents.clear();
    child.op = Operator::replaced_invalid;
    child.replaced_invalid = true;
    child.body_born = iteration;
  }
  return child;
}

}  // namespace adam::evo
