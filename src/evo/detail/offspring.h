#pragma once
// Making one child of an iteration: parents drawn by rank, crossover with probability
// crossover_rate, then mutation; an invalid result is replaced by a random robot.

#include <cstdint>
#include <vector>

#include "evo/config.h"
#include "evo/individual.h"
#include "evo/selection.h"

namespace adam::evo {

struct Child {
  robot::Robot robot;
  std::vector<std::uint64_t> parents;  ///< ids: the parent, or mother then father; none if replaced
  Operator op = Operator::mutation;
  bool replaced_invalid = false;       ///< the operators gave an invalid robot
  int body_born = 0;                   ///< the mother's, if the body is hers (robot::same_body); else `iteration`
};

/// Child `index` of iteration `iteration` (>= 1), from `population` ranked by `ranking`.
/// NOTE: determinism. Its draws come from stream(run_seed, iteration, index, ...) only.
Child make_child(const std::vector<Individual>& population, const Ranking& ranking, const Config& config,
                 std::uint64_t run_seed, int iteration, int index);

}  // namespace adam::evo
