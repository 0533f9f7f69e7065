#include "evo/selection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace adam::evo {

namespace {

// NaN ranks last
double sort_key(double f) { return std::isnan(f) ? -std::numeric_limits<double>::infinity() : f; }

}  // namespace

Ranking rank_by_fitness(const std::vector<double>& fitness) {
  const auto key = [&](int i) { return sort_key(fitness[static_cast<std::size_t>(i)]); };
  Ranking out;
  out.order.resize(fitness.size());
  std::iota(out.order.begin(), out.order.end(), 0);
  std::stable_sort(out.order.begin(), out.order.end(), [&](int a, int b) { return key(a) > key(b); });
  out.rank.resize(fitness.size());
  for (std::size_t r = 0; r < out.order.size(); ++r)
    out.rank[static_cast<std::size_t>(out.order[r])] = static_cast<int>(r);
  return out;
}

Ranking rank_by_fitness_and_age(const std::vector<double>& fitness, const std::vector<int>& age) {
  // fitness order, the younger first among equals: everyone who outranks a member comes
  // before it, and those are exactly the earlier members that are no older
  Ranking out;
  out.order.resize(fitness.size());
  std::iota(out.order.begin(), out.order.end(), 0);
  std::stable_sort(out.order.begin(), out.order.end(), [&](int a, int b) {
    const double fa = sort_key(fitness[static_cast<std::size_t>(a)]);
    const double fb = sort_key(fitness[static_cast<std::size_t>(b)]);
    return fa > fb || (fa == fb && age[static_cast<std::size_t>(a)] < age[static_cast<std::size_t>(b)]);
  });
  // a member's layer is one more than the deepest layer among the earlier members no
  // older than it, members equal in fitness and age excepted (they share a layer): a
  // prefix maximum over ages, kept in a Fenwick tree, so O(N log N)
  std::vector<int> ages(age.begin(), age.end());
  std::sort(ages.begin(), ages.end());
  ages.erase(std::unique(ages.begin(), ages.end()), ages.end());
  const auto slot_of = [&](int i) {
    const int a = age[static_cast<std::size_t>(i)];
    return static_cast<std::size_t>(std::lower_bound(ages.begin(), ages.end(), a) - ages.begin()) + 1;
  };
  std::vector<int> deepest(ages.size() + 1, 0);  // 1-based; 0: no member there yet
  std::vector<int> layer(fitness.size(), 0);
  for (std::size_t first = 0; first < out.order.size();) {
    const int lead = out.order[first];
    std::size_t last = first + 1;
    while (last < out.order.size() && sort_key(fitness[static_cast<std::size_t>(out.order[last])]) ==
                                          sort_key(fitness[static_cast<std::size_t>(lead)]) &&
           age[static_cast<std::size_t>(out.order[last])] == age[static_cast<std::size_t>(lead)])
      ++last;
    const std::size_t slot = slot_of(lead);
    int above = 0;
    for (std::size_t k = slot; k > 0; k -= k & (~k + 1)) above = std::max(above, deepest[k]);
    for (std::size_t r = first; r < last; ++r) layer[static_cast<std::size_t>(out.order[r])] = above + 1;
    for (std::size_t k = slot; k < deepest.size(); k += k & (~k + 1)) deepest[k] = std::max(deepest[k], above + 1);
    first = last;
  }
  std::stable_sort(out.order.begin(), out.order.end(), [&](int a, int b) {
    return layer[static_cast<std::size_t>(a)] < layer[static_cast<std::size_t>(b)];
  });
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
