#include "evo/selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace adam::evo {
namespace {

TEST(Selection, RanksHighestFirstWithIndexTiebreak) {
  const Ranking r = rank_by_fitness({1.0, 3.0, 2.0, 3.0, std::nan(""), -1.0});
  EXPECT_EQ(r.order, (std::vector<int>{1, 3, 2, 0, 5, 4}));
  EXPECT_EQ(r.rank, (std::vector<int>{3, 0, 2, 1, 5, 4}));
}

TEST(Selection, ProbabilitiesSumToOne) {
  for (int n : {2, 3, 10, 50}) {
    double ps = 0, pr = 0;
    for (int r = 0; r < n; ++r) {
      ps += parent_probability(r, n);
      pr += replacement_probability(r, n);
    }
    EXPECT_NEAR(ps, 1.0, 1e-12);
    EXPECT_NEAR(pr, 1.0, 1e-12);
  }
  EXPECT_EQ(replacement_probability(0, 10), 0.0);
  EXPECT_DOUBLE_EQ(parent_probability(0, 10), 10.0 / 55.0);
  EXPECT_DOUBLE_EQ(replacement_probability(9, 10), 9.0 / 45.0);
}

// fitness in shuffled order, so that ranks and indices differ
const std::vector<double> kFitness = {0.3, 2.5, -1.0, 7.0, 0.0, 4.2, 1.1, 3.3, -0.5, 5.0};

double chi_square(const std::vector<int>& counts, const Ranking& ranking, int draws, double (*p)(int, int)) {
  const int n = static_cast<int>(counts.size());
  double chi2 = 0;
  for (int i = 0; i < n; ++i) {
    const double expected = draws * p(ranking.rank[static_cast<std::size_t>(i)], n);
    if (expected == 0) continue;
    const double d = counts[static_cast<std::size_t>(i)] - expected;
    chi2 += d * d / expected;
  }
  return chi2;
}

TEST(Selection, ParentFrequenciesMatchPs) {
  const Ranking ranking = rank_by_fitness(kFitness);
  const int draws = 100000;
  std::vector<int> counts(kFitness.size());
  core::Rng rng(101);
  for (int k = 0; k < draws; ++k) ++counts[static_cast<std::size_t>(select_parent(ranking, rng))];
  // 9 degrees of freedom: P(chi2 > 27.88) = 0.001
  EXPECT_LT(chi_square(counts, ranking, draws, parent_probability), 27.88);
  // and the best is the likeliest
  EXPECT_EQ(std::max_element(counts.begin(), counts.end()) - counts.begin(), 3);
}

TEST(Selection, ReplacementFrequenciesMatchPrAndNeverHitTheBest) {
  const Ranking ranking = rank_by_fitness(kFitness);
  const int draws = 100000;
  std::vector<int> counts(kFitness.size());
  core::Rng rng(102);
  for (int k = 0; k < draws; ++k) ++counts[static_cast<std::size_t>(select_replaced(ranking, rng))];
  EXPECT_EQ(counts[3], 0);  // fitness 7.0, rank 0
  // 8 degrees of freedom (rank 0 has p = 0): P(chi2 > 26.12) = 0.001
  EXPECT_LT(chi_square(counts, ranking, draws, replacement_probability), 26.12);
  EXPECT_EQ(std::max_element(counts.begin(), counts.end()) - counts.begin(), 2);  // the worst
}

TEST(Selection, AWrongDistributionFailsTheChiSquare) {
  // the same statistic rejects uniform draws, so the tests above can fail
  const Ranking ranking = rank_by_fitness(kFitness);
  const int draws = 100000;
  std::vector<int> counts(kFitness.size());
  core::Rng rng(103);
  for (int k = 0; k < draws; ++k) ++counts[rng.below(kFitness.size())];
  EXPECT_GT(chi_square(counts, ranking, draws, parent_probability), 1000);
}

TEST(Selection, RanksByFitnessAndAgeInLayers) {
  // member:          0    1    2    3    4    5    6
  const Ranking r = rank_by_fitness_and_age({5.0, 4.0, 6.0, 3.0, 4.0, 2.0, 1.0}, {3, 0, 5, 1, 0, 0, 2});
  // first layer: nobody is at least as fit and no older (1 and 4 are equal, so share it);
  // then 3 and 5, which 1 outranks; then 6, which 3 outranks
  EXPECT_EQ(r.order, (std::vector<int>{2, 0, 1, 4, 3, 5, 6}));
  EXPECT_EQ(r.rank, (std::vector<int>{1, 2, 0, 4, 3, 5, 6}));
}

// the layers by their definition, in O(N^2): one more than the deepest layer of the
// members that are at least as fit and no older, and better in one of the two
std::vector<int> layers_by_definition(const std::vector<double>& f, const std::vector<int>& age) {
  const std::size_t n = f.size();
  std::vector<int> layer(n, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (f[j] >= f[i] && age[j] <= age[i] && (f[j] > f[i] || age[j] < age[i]) && layer[i] < layer[j] + 1) {
          layer[i] = layer[j] + 1;
          changed = true;
        }
  }
  return layer;
}

TEST(Selection, AgeLayersAgreeWithTheirDefinition) {
  core::Rng rng(105);
  for (int trial = 0; trial < 200; ++trial) {
    const auto n = static_cast<std::size_t>(rng.between(1, 60));
    const bool same_age = trial % 10 == 0;
    std::vector<double> f(n);
    std::vector<int> age(n);
    for (std::size_t i = 0; i < n; ++i) {
      f[i] = static_cast<double>(rng.below(8));  // few values, so that ties are common
      age[i] = same_age ? 4 : static_cast<int>(rng.below(6));
    }
    const Ranking r = rank_by_fitness_and_age(f, age);
    const std::vector<int> layer = layers_by_definition(f, age);
    ASSERT_EQ(r.order.size(), n);
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(r.rank[static_cast<std::size_t>(r.order[k])], static_cast<int>(k));
    for (std::size_t k = 1; k < n; ++k) {
      const auto a = static_cast<std::size_t>(r.order[k - 1]), b = static_cast<std::size_t>(r.order[k]);
      // by layer, then by fitness, then by index
      ASSERT_TRUE(layer[a] < layer[b] || (layer[a] == layer[b] && (f[a] > f[b] || (f[a] == f[b] && a < b))))
          << "trial " << trial << ", ranks " << k - 1 << " and " << k;
    }
    // the fittest is never replaced, and with one age the ranking is by fitness alone
    EXPECT_EQ(f[static_cast<std::size_t>(r.order[0])], *std::max_element(f.begin(), f.end()));
    if (same_age) {
      EXPECT_EQ(r.order, rank_by_fitness(f).order);
    }
  }
}

TEST(Selection, TwoMembers) {
  const Ranking ranking = rank_by_fitness({1.0, 2.0});
  core::Rng rng(104);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(select_replaced(ranking, rng), 0);
}

}  // namespace
}  // namespace adam::evo
