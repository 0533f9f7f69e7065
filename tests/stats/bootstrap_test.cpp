// The bootstrap band: it holds the mean, narrows as the sample grows (as 1/sqrt(n)), is
// the same for the same seed, and a band over curves is each column's own interval.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stats/bootstrap.h"
#include "stats/describe.h"

namespace adam::stats {
namespace {

std::vector<double> normal_sample(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> d(2.0, 0.5);
  std::vector<double> v(n);
  for (auto& x : v) x = d(random);
  return v;
}

// n values spread evenly over [0, 1): a sample whose spread is exactly the uniform
// distribution's (sd 1/sqrt(12)), shuffled by nothing but its size
std::vector<double> even_sample(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
  return v;
}

TEST(Bootstrap, TheIntervalHoldsTheMeanAndNarrowsAsSamplesGrow) {
  double previous = 1e9;
  for (const std::size_t n : {5u, 20u, 80u, 320u}) {
    SCOPED_TRACE(n);
    const auto sample = even_sample(n);
    const Interval i = bootstrap_mean(sample);
    EXPECT_DOUBLE_EQ(i.estimate, mean(sample));
    EXPECT_LT(i.lo, i.estimate);
    EXPECT_GT(i.hi, i.estimate);
    const double width = i.hi - i.lo;
    // the normal theory interval of the mean from the sample's own spread: 2 x 1.96 s / sqrt(n),
    // with s the plug-in standard deviation the bootstrap resamples
    double ss = 0;
    for (const double v : sample) ss += (v - i.estimate) * (v - i.estimate);
    const double expected = 2 * 1.96 * std::sqrt(ss / static_cast<double>(n)) / std::sqrt(static_cast<double>(n));
    EXPECT_NEAR(width, expected, expected * 0.12);
    EXPECT_LT(width, previous * 0.6) << "four times the values: about half the width";
    previous = width;
  }
}

TEST(Bootstrap, NinetyFivePercentIntervalsCoverTheTrueMeanMostOfTheTime) {
  int covered = 0;
  const int samples = 200;
  for (int s = 0; s < samples; ++s) {
    const Interval i = bootstrap_mean(normal_sample(30, 1000u + static_cast<unsigned>(s)), {500, 0.95, 9});
    covered += i.lo <= 2.0 && 2.0 <= i.hi;
  }
  // 95 % nominal; the percentile bootstrap runs a little short at n = 30
  EXPECT_GE(covered, 176);
  EXPECT_LE(covered, 198);
}

TEST(Bootstrap, TheSameSeedGivesTheSameBandAndAnotherSeedAnother) {
  const auto sample = normal_sample(15, 4);
  const Interval a = bootstrap_mean(sample, {2000, 0.95, 1});
  const Interval b = bootstrap_mean(sample, {2000, 0.95, 1});
  const Interval c = bootstrap_mean(sample, {2000, 0.95, 2});
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_NEAR(a.lo, c.lo, 0.05);
}

TEST(Bootstrap, ACurveBandIsEachColumnsOwnInterval) {
  std::vector<std::vector<double>> rows;
  for (unsigned r = 0; r < 12; ++r) rows.push_back(normal_sample(6, 50 + r));
  const auto band = bootstrap_mean_band(rows);
  ASSERT_EQ(band.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    std::vector<double> column;
    for (const auto& r : rows) column.push_back(r[c]);
    const Interval alone = bootstrap_mean(column);
    EXPECT_EQ(band[c].estimate, alone.estimate);
    EXPECT_EQ(band[c].lo, alone.lo);
    EXPECT_EQ(band[c].hi, alone.hi);
  }
}

TEST(Bootstrap, EdgeCases) {
  EXPECT_TRUE(bootstrap_mean_band({}).empty());
  const Interval one = bootstrap_mean({3.5});
  EXPECT_EQ(one.lo, 3.5);
  EXPECT_EQ(one.hi, 3.5);
  const Interval same = bootstrap_mean({1.0, 1.0, 1.0});
  EXPECT_EQ(same.hi - same.lo, 0.0);
  EXPECT_THROW(bootstrap_mean_band({{1.0, 2.0}, {1.0}}), std::invalid_argument);
  EXPECT_THROW(bootstrap_mean({1.0}, {10, 0.95, 1}), std::invalid_argument);
  EXPECT_THROW(bootstrap_mean({}), std::invalid_argument);
}

TEST(Resampler, DrawsWithReplacementFromItsOwnStreams) {
  const Resampler r(10, 5);
  EXPECT_EQ(r.draw(3), r.draw(3));
  EXPECT_NE(r.draw(3), r.draw(4));
  std::vector<int> seen(10);
  for (int k = 0; k < 200; ++k)
    for (const std::size_t i : r.draw(k)) ++seen[i];
  for (const int count : seen) EXPECT_GT(count, 120);  // 200 each on average
}

TEST(Describe, QuantilesAreRsTypeSeven) {
  const std::vector<double> v = {7, 1, 3, 5};  // sorted 1 3 5 7
  EXPECT_EQ(median(v), 4.0);
  EXPECT_EQ(quantile(v, 0.25), 2.5);   // R: quantile(c(1,3,5,7), 0.25) = 2.5
  EXPECT_EQ(quantile(v, 0.75), 5.5);
  EXPECT_EQ(quantile(v, 0.0), 1.0);
  EXPECT_EQ(quantile(v, 1.0), 7.0);
  EXPECT_EQ(mean(v), 4.0);
  EXPECT_TRUE(std::isnan(median({})));
  const FiveNumbers f = five_numbers({1, 2, 3, 4, 5, 6, 7, 8, 100});
  EXPECT_EQ(f.q1, 3.0);
  EXPECT_EQ(f.median, 5.0);
  EXPECT_EQ(f.q3, 7.0);
  EXPECT_EQ(f.low_whisker, 1.0);
  EXPECT_EQ(f.high_whisker, 8.0) << "100 is beyond 7 + 1.5 x 4: an outlier";
}

}  // namespace
}  // namespace adam::stats
