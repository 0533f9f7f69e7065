#include "runs/saved_robots.h"

#include "core/numbers.h"
#include "script/printer.h"

namespace adam::runs {

std::string robot_script(const robot::Robot& robot, const std::string& name, std::vector<std::string> comments) {
  robot::Robot named = robot;
  named.name = name;
  return script::print_robot(named, std::move(comments));
}

std::string fitness_line(double fitness, double seconds) {
  return "fitness " + core::format_double(fitness) + " m: the distance covered in " + core::format_double(seconds) + " s";
}

std::string best_script(const evo::NewBest& best, std::uint64_t seed, double seconds) {
  return robot_script(
      best.robot, "best_" + std::to_string(best.id),
      {fitness_line(best.fitness, seconds),
       "id " + std::to_string(best.id) + ", the best so far from iteration " + std::to_string(best.iteration),
       "seed " + std::to_string(seed) + "; check with: adam simulate THIS_FILE --config config.toml"});
}

std::string fame_script(const evo::Individual& ind, int rank, double seconds) {
  return robot_script(ind.robot, "fame_" + std::to_string(ind.id),
                      {"rank " + std::to_string(rank) + " of the final population", fitness_line(ind.fitness, seconds),
                       "id " + std::to_string(ind.id) + ", born in iteration " + std::to_string(ind.born) + " by " +
                           std::string(evo::operator_name(ind.op))});
}

}  // namespace adam::runs
