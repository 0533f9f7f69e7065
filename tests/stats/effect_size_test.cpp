// A12 against its definition, counted pair by pair, and its magnitudes at Vargha and
// Delaney's thresholds.

#include <gtest/gtest.h>

#include <random>

#include "stats/effect_size.h"

namespace adam::stats {
namespace {

double a12_by_definition(const std::vector<double>& x, const std::vector<double>& y) {
  double wins = 0;
  for (const double a : x)
    for (const double b : y) wins += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  return wins / static_cast<double>(x.size() * y.size());
}

TEST(A12, IsTheProbabilityOfBeingLargerTiesCountingHalf) {
  std::mt19937 random(3);
  std::uniform_int_distribution<int> value(0, 9);  // few distinct values: many ties
  for (std::size_t trial = 0; trial < 50; ++trial) {
    std::vector<double> x(1 + trial % 13), y(1 + trial % 7);
    for (auto& v : x) v = value(random);
    for (auto& v : y) v = value(random) + static_cast<int>(trial % 3);
    EXPECT_DOUBLE_EQ(vargha_delaney_a12(x, y), a12_by_definition(x, y)) << trial;
    EXPECT_DOUBLE_EQ(vargha_delaney_a12(x, y) + vargha_delaney_a12(y, x), 1.0);
  }
  EXPECT_EQ(vargha_delaney_a12({3, 4}, {1, 2}), 1.0);
  EXPECT_EQ(vargha_delaney_a12({1, 2}, {3, 4}), 0.0);
  EXPECT_EQ(vargha_delaney_a12({1, 2}, {2, 1}), 0.5);
  EXPECT_THROW(vargha_delaney_a12({}, {1}), std::invalid_argument);
}

TEST(A12, MagnitudesFollowVarghaAndDelaney) {
  EXPECT_EQ(a12_magnitude(0.5), Magnitude::negligible);
  EXPECT_EQ(a12_magnitude(0.55), Magnitude::negligible);
  EXPECT_EQ(a12_magnitude(0.56), Magnitude::small);
  EXPECT_EQ(a12_magnitude(0.36), Magnitude::medium);  // symmetric about 0.5
  EXPECT_EQ(a12_magnitude(0.64), Magnitude::medium);
  EXPECT_EQ(a12_magnitude(0.71), Magnitude::large);
  EXPECT_EQ(a12_magnitude(0.0), Magnitude::large);
  EXPECT_EQ(magnitude_name(Magnitude::medium), "medium");
}

}  // namespace
}  // namespace adam::stats
