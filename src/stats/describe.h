#pragma once
// The numbers that describe a sample: mean, median, quantiles, and the five numbers of a
// box plot. Every function takes the values in any order and leaves the caller's copy alone.

#include <vector>

namespace adam::stats {

/// The arithmetic mean; NaN for an empty sample.
double mean(const std::vector<double>& values);

/// The middle value (the mean of the two middle ones for an even count); NaN when empty.
double median(const std::vector<double>& values);

/// The `p` quantile, p in [0, 1], interpolated between order statistics as R's default
/// (type 7: at position (n - 1) p of the sorted values); NaN when empty.
double quantile(const std::vector<double>& values, double p);

/// What a box plot draws: the quartiles, and whiskers to the most extreme values within
/// 1.5 interquartile ranges of the box (Tukey); values beyond them are outliers.
struct FiveNumbers {
  double low_whisker = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double high_whisker = 0.0;
};

/// The box of a non-empty sample; all NaN when it is empty.
FiveNumbers five_numbers(const std::vector<double>& values);

}  // namespace adam::stats
