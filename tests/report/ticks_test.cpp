// Axes hold their data, tick at nice values, and say enough decimals.

#include "report/ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace adam::report {
namespace {

// step = m * 10^k with m in {1, 2, 2.5, 5}
bool is_nice(double step) {
  const double k = std::floor(std::log10(step));
  const double m = step / std::pow(10.0, k);
  for (const double nice : {1.0, 2.0, 2.5, 5.0})
    if (std::abs(m - nice) < 1e-9) return true;
  return false;
}

TEST(Ticks, HoldTheRangeAtNiceValues) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {0.0, 1.266}, {0.0, 60.0}, {0.013, 0.0197}, {-3.2, 7.9}, {100.0, 12345.0}, {0.0, 0.0004}}) {
    const Axis a = nice_axis(lo, hi, 5);
    EXPECT_LE(a.lo, lo) << lo << ".." << hi;
    EXPECT_GE(a.hi, hi) << lo << ".." << hi;
    EXPECT_TRUE(is_nice(a.step)) << a.step;
    ASSERT_GE(a.ticks.size(), 3u) << lo << ".." << hi;
    EXPECT_LE(a.ticks.size(), 12u) << lo << ".." << hi;
    EXPECT_DOUBLE_EQ(a.ticks.front(), a.lo);
    EXPECT_NEAR(a.ticks.back(), a.hi, a.step * 1e-9);
  }
}

TEST(Ticks, DistanceAxisOfADemoRun) {
  const Axis a = nice_axis(0.0, 1.266, 5);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 1.5);
  EXPECT_DOUBLE_EQ(a.step, 0.5);
  EXPECT_EQ(tick_label(a, 0.5), "0.5");
  EXPECT_EQ(tick_label(a, 0.0), "0.0");
}

TEST(Ticks, DecimalsTellTicksApart) {
  EXPECT_EQ(nice_axis(0.0, 0.1, 4).decimals, 3);  // step 0.025
  EXPECT_EQ(nice_axis(0.0, 60.0, 6).decimals, 0);
  const Axis a = nice_axis(0.0, 0.0004, 4);
  EXPECT_NE(tick_label(a, a.ticks[1]), tick_label(a, a.ticks[2]));
}

TEST(Ticks, DegenerateRangesGetASpan) {
  const Axis zero = nice_axis(0.0, 0.0);
  EXPECT_DOUBLE_EQ(zero.lo, 0.0);
  EXPECT_GT(zero.hi, 0.0);
  const Axis one = nice_axis(3.0, 3.0);
  EXPECT_LT(one.lo, 3.0);
  EXPECT_GT(one.hi, 3.0);
  const Axis nan = nice_axis(std::nan(""), 1.0);
  EXPECT_LT(nan.lo, nan.hi);
  const Axis swapped = nice_axis(5.0, 1.0);
  EXPECT_LE(swapped.lo, 1.0);
  EXPECT_GE(swapped.hi, 5.0);
}

TEST(Ticks, IntegerAxesStepByWholeNumbers) {
  const Axis a = nice_axis(0.0, 3.0, 8, true);
  EXPECT_DOUBLE_EQ(a.step, 1.0);
  EXPECT_EQ(a.decimals, 0);
  for (const double t : a.ticks) EXPECT_DOUBLE_EQ(t, std::round(t));
}

}  // namespace
}  // namespace adam::report
