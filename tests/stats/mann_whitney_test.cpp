// The Mann–Whitney U test against values computed elsewhere: the exact distribution of U
// from Mann and Whitney's own table, the critical values printed in statistics textbooks,
// R's documented example, and, for the normal approximation with ties, the permutation
// variance of the mid-ranks and a permutation test.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "stats/rank_test.h"

namespace adam::stats {
namespace {

TEST(MannWhitney, ExactDistributionMatchesMannAndWhitneysTable) {
  // Mann & Whitney (1947), Table I: P(U <= u) for n = m = 4 and n = m = 5
  const double four[] = {0.014, 0.029, 0.057, 0.100, 0.171, 0.243, 0.343, 0.443, 0.557};
  for (int u = 0; u < 9; ++u) EXPECT_NEAR(exact_u_cdf(4, 4, u), four[u], 0.0005) << u;
  const double five[] = {0.004, 0.008, 0.016, 0.028, 0.048, 0.075, 0.111, 0.155, 0.210, 0.274, 0.345, 0.421, 0.500};
  for (int u = 0; u < 13; ++u) EXPECT_NEAR(exact_u_cdf(5, 5, u), five[u], 0.0005) << u;
  // the smallest tail is one ordering of C(m+n, m)
  EXPECT_DOUBLE_EQ(exact_u_cdf(4, 4, 0), 1.0 / 70.0);
  EXPECT_DOUBLE_EQ(exact_u_cdf(3, 7, 0), 1.0 / 120.0);
  EXPECT_DOUBLE_EQ(exact_u_cdf(6, 9, 54), 1.0);
}

TEST(MannWhitney, ExactTailsGiveTheTablesCriticalValues) {
  // two-sided alpha = 0.05: the largest U with P(U <= U_crit) <= 0.025, as the usual
  // tables of critical values print them
  struct Case {
    int m, n, critical;
  };
  for (const Case c : {Case{5, 5, 2}, Case{8, 8, 13}, Case{10, 10, 23}, Case{20, 20, 127}, Case{5, 10, 8},
                       Case{6, 9, 10}, Case{3, 7, 1}}) {
    SCOPED_TRACE(std::to_string(c.m) + "x" + std::to_string(c.n));
    EXPECT_LE(exact_u_cdf(c.m, c.n, c.critical), 0.025);
    EXPECT_GT(exact_u_cdf(c.m, c.n, c.critical + 1), 0.025);
  }
}

TEST(MannWhitney, RsDocumentedExampleHasItsPValue) {
  // R's ?wilcox.test (Hollander & Wolfe): W = 35, one-sided p = 0.1272, so two-sided 0.2544
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const RankTest t = mann_whitney(x, y);
  EXPECT_EQ(t.u, 35.0);
  EXPECT_EQ(t.method, PMethod::exact);
  EXPECT_FALSE(t.ties);
  EXPECT_NEAR(t.p, 0.2544, 0.00005);
  // the test is symmetric in its samples: U becomes m n - U, p stays
  const RankTest back = mann_whitney(y, x);
  EXPECT_EQ(back.u, 15.0);
  EXPECT_DOUBLE_EQ(back.p, t.p);
}

TEST(MannWhitney, SeparatedSamplesGiveTheSmallestExactP) {
  const std::vector<double> low = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::vector<double> high = {11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  const RankTest t = mann_whitney(high, low);
  EXPECT_EQ(t.u, 100.0);
  EXPECT_NEAR(t.p, 2.0 / 184756.0, 1e-15);  // 2 / C(20, 10)
  EXPECT_EQ(mann_whitney(low, low).p, 1.0);
}

// the variance of U with ties, computed as the permutation variance of the rank sum of
// the first sample: m n / (N (N - 1)) sum (r - (N + 1)/2)^2
double permutation_variance(const std::vector<double>& pooled, std::size_t m) {
  const std::size_t total = pooled.size();
  std::vector<double> ranks(total);
  for (std::size_t i = 0; i < total; ++i) {
    double below = 0, equal = 0;
    for (const double v : pooled) {
      below += v < pooled[i];
      equal += v == pooled[i];
    }
    ranks[i] = below + (equal + 1.0) / 2.0;
  }
  const double centre = (static_cast<double>(total) + 1.0) / 2.0;
  double ss = 0;
  for (const double r : ranks) ss += (r - centre) * (r - centre);
  const auto n = static_cast<double>(total - m);
  return static_cast<double>(m) * n / (static_cast<double>(total) * (static_cast<double>(total) - 1.0)) * ss;
}

TEST(MannWhitney, TiesUseTheNormalApproximationWithTheTieCorrectedVariance) {
  // fitness values that tie, as runs that end on the same robot do
  const std::vector<double> x = {1.0, 1.0, 2.0, 3.0, 3.0, 3.0, 4.0, 5.0, 5.0, 6.0, 7.0, 7.0};
  const std::vector<double> y = {0.5, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0};
  const RankTest t = mann_whitney(x, y);
  EXPECT_TRUE(t.ties);
  EXPECT_EQ(t.method, PMethod::normal);
  double u = 0;  // by its definition
  for (const double a : x)
    for (const double b : y) u += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  EXPECT_EQ(t.u, u);
  std::vector<double> pooled = x;
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double sd = std::sqrt(permutation_variance(pooled, x.size()));
  const double z = (std::fabs(u - 60.0) - 0.5) / sd;
  EXPECT_NEAR(t.z, z, 1e-12);
  EXPECT_NEAR(t.p, std::erfc(z / std::sqrt(2.0)), 1e-12);
}

TEST(MannWhitney, TheNormalApproximationAgreesWithAPermutationTest) {
  // 60 and 60 values: above the exact method's sizes; the permutation test's p-value,
  // from 20 000 random relabellings, is within its own sampling error of the formula's
  std::mt19937_64 random(7);
  std::normal_distribution<double> a(0.0, 1.0), b(0.3, 1.0);
  std::vector<double> x(60), y(60);
  for (auto& v : x) v = std::round(a(random) * 4.0) / 4.0;  // rounded: many ties
  for (auto& v : y) v = std::round(b(random) * 4.0) / 4.0;
  const RankTest t = mann_whitney(x, y);
  ASSERT_EQ(t.method, PMethod::normal);
  std::vector<double> pooled = x;
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double centre = 60.0 * 60.0 / 2.0;
  int as_extreme = 0;
  const int trials = 20000;
  for (int k = 0; k < trials; ++k) {
    std::shuffle(pooled.begin(), pooled.end(), random);
    const std::vector<double> px(pooled.begin(), pooled.begin() + 60), py(pooled.begin() + 60, pooled.end());
    as_extreme += std::fabs(mann_whitney(px, py).u - centre) >= std::fabs(t.u - centre);
  }
  const double permutation_p = static_cast<double>(as_extreme) / trials;
  EXPECT_GT(t.p, 0.002);  // a p-value the permutations can resolve
  EXPECT_LT(t.p, 0.5);
  EXPECT_NEAR(t.p, permutation_p, 4.0 * std::sqrt(permutation_p * (1 - permutation_p) / trials) + 0.005);
}

TEST(MannWhitney, LargeSamplesWithoutTiesUseTheNormalApproximation) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(2 * i);
    y.push_back(2 * i + 1);
  }
  const RankTest t = mann_whitney(x, y);
  EXPECT_EQ(t.method, PMethod::normal);
  EXPECT_FALSE(t.ties);
  // U = 1225 of 2500, so z = (|1225 - 1250| - 0.5) / sqrt(50 50 101 / 12)
  EXPECT_NEAR(t.z, -24.5 / std::sqrt(2500.0 * 101.0 / 12.0), 1e-12);
}

TEST(MannWhitney, AllValuesEqualIsNoEvidence) {
  const RankTest t = mann_whitney({2, 2, 2}, {2, 2});
  EXPECT_EQ(t.p, 1.0);
  EXPECT_EQ(t.u, 3.0);
  EXPECT_THROW(mann_whitney({}, {1.0}), std::invalid_argument);
}

TEST(Holm, AdjustsBySortedRankAndNeverDecreases) {
  // p sorted: 0.01 (x3), 0.02 (x2 -> 0.04), 0.04 (x1 -> 0.04)
  const auto adjusted = holm_adjusted({0.04, 0.01, 0.02});
  EXPECT_DOUBLE_EQ(adjusted[1], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.04);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);
  EXPECT_EQ(holm_adjusted({0.6, 0.7})[1], 1.0);
}

}  // namespace
}  // namespace adam::stats
