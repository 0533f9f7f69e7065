#include "stats/describe.h"

#include <algorithm>
#include <boost/math/statistics/univariate_statistics.hpp>
#include <cmath>
#include <limits>

namespace adam::stats {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sorted_quantile(const std::vector<double>& sorted, double p) {
  const double at = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = at - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}
}  // namespace

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  return boost::math::statistics::mean(values);
}

double median(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  std::vector<double> copy = values;  // Boost's median reorders its input
  return boost::math::statistics::median(copy);
}

double quantile(const std::vector<double>& values, double p) {
  if (values.empty()) return kNaN;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  return sorted_quantile(sorted, p);
}

FiveNumbers five_numbers(const std::vector<double>& values) {
  if (values.empty()) return {kNaN, kNaN, kNaN, kNaN, kNaN};
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  FiveNumbers f;
  f.q1 = sorted_quantile(sorted, 0.25);
  f.median = sorted_quantile(sorted, 0.5);
  f.q3 = sorted_quantile(sorted, 0.75);
  const double reach = 1.5 * (f.q3 - f.q1);
  f.low_whisker = f.q1;
  f.high_whisker = f.q3;
  for (const double v : sorted) {
    if (v >= f.q1 - reach) f.low_whisker = std::min(f.low_whisker, v);
    if (v <= f.q3 + reach) f.high_whisker = std::max(f.high_whisker, v);
  }
  return f;
}

}  // namespace adam::stats
