#include "evo/selection.h"

#include <gtest/gtest.h>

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

TEST(Selection, TwoMembers) {
  const Ranking ranking = rank_by_fitness({1.0, 2.0});
  core::Rng rng(104);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(select_replaced(ranking, rng), 0);
}

}  // namespace
}  // namespace adam::evo
