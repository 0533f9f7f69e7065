#include "evo/selection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace adam::evo {

Ranking rank_by_fitness(const std::vector<double>& fitness) {
  const auto key = [&](int i) {
    const double f = fitness[static_cast<std::size_t>(i)];
    return std::isnan(f) ? -std::numeric_limits<double>::infinity() : f;
  };
  Ranking out;
  out.order.resize(fitness.size());
  std::iota(out.order.begin(), out.order.end(), 0);
  std::stable_sort(out.order.begin(), out.order.end(), [&](int a, int b) { return key(a) > key(b); });
  out.rank.resize(fitness.size());
  for (std::size_t r = 0; r < out.order.size(); ++r)
    out.rank[static_cast<std::size_t>(out.order[r])] = static_cast<int>(r);
  return out;
}

int select_parent(const Ranking& ranking, core::Rng& rng) {
  // rank r has weight N - r; the weights sum to N (N + 1) / 2
  const std::uint64_t n = ranking.order.size();
  std::uint64_t x = rng.below(n * (n + 1) / 2);
  for (std::uint64_t r = 0; r < n; ++r) {
    const std::uint64_t weight = n - r;
    if (x < weight) return ranking.order[r];
    x -= weight;
  }
  return ranking.order.back();  // not reached: x < the sum of the weights
}

int select_replaced(const Ranking& ranking, core::Rng& rng) {
  // rank r has weight r; the weights sum to N (N - 1) / 2
  const std::uint64_t n = ranking.order.size();
  std::uint64_t x = rng.below(n * (n - 1) / 2);
  for (std::uint64_t r = 1; r < n; ++r) {
    if (x < r) return ranking.order[r];
    x -= r;
  }
  return ranking.order.back();  // not reached
}

double parent_probability(int rank, int n) {
  return static_cast<double>(n - rank) / (static_cast<double>(n) * (n + 1) / 2.0);
}

double replacement_probability(int rank, int n) {
  return static_cast<double>(rank) / (static_cast<double>(n) * (n - 1) / 2.0);
}

}  // namespace adam::evo
