#pragma once
// Rank-proportional roulette. With N members ranked r = 0 (best) ... N-1 (worst):
//   a parent is member i with probability      p_s(i) = (N - r(i)) / sum(r + 1)
//   the member replaced is i with probability  p_r(i) = r(i) / sum(r)
// so the best is the likeliest parent and is never replaced.
//
// NOTE: determinism. Ranks come from a stable sort with the member index as tiebreak, and
// the wheels are spun with integer weights (no floating-point sums), so a draw depends only
// on the fitness values and the generator.

#include <vector>

#include "core/rng.h"

namespace adam::evo {

struct Ranking {
  std::vector<int> order;  ///< (nmember) order[r] = member of rank r, best first
  std::vector<int> rank;   ///< (nmember) rank[i] = rank of member i
};

/// Ranks by fitness, highest first; equal fitness: lower index first; NaN ranks last.
Ranking rank_by_fitness(const std::vector<double>& fitness);

/// Ranks by layers of non-domination over (fitness, higher is better; age, lower is
/// better), the first layer first, each layer by fitness as rank_by_fitness does. A member
/// is outranked only by members that are at least as fit and no older; so the fittest is
/// rank 0, and a young member is ranked against the members as young as it or younger.
Ranking rank_by_fitness_and_age(const std::vector<double>& fitness, const std::vector<int>& age);

/// A member drawn with p_s.
int select_parent(const Ranking& ranking, core::Rng& rng);

/// A member drawn with p_r; needs at least two members.
int select_replaced(const Ranking& ranking, core::Rng& rng);

/// p_s and p_r of rank `rank` among `n` members.
double parent_probability(int rank, int n);
double replacement_probability(int rank, int n);

}  // namespace adam::evo
