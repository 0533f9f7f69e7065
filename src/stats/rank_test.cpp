#include "stats/rank_test.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace adam::stats {

namespace {

// U's distribution for every pair of sizes up to (m, n), built up from the recurrence
//   p(m, n, u) = m/(m+n) p(m-1, n, u-n) + n/(m+n) p(m, n-1, u)
// (the largest pooled value is an x, which beats all n y's, or a y), which adds
// probabilities only, so it stays accurate where the counts of orderings would not fit.
// Returns P(U = u) for u in [0, m n].
std::vector<double> exact_u_distribution(int m, int n) {
  // row[i] holds p(i, j, .) for the j of the current sweep
  std::vector<std::vector<double>> row(static_cast<std::size_t>(m) + 1);
  for (int i = 0; i <= m; ++i) row[static_cast<std::size_t>(i)] = {1.0};  // j = 0: U is 0
  for (int j = 1; j <= n; ++j) {
    std::vector<std::vector<double>> next(static_cast<std::size_t>(m) + 1);
    next[0] = {1.0};  // i = 0: U is 0
    for (int i = 1; i <= m; ++i) {
      std::vector<double> p(static_cast<std::size_t>(i) * static_cast<std::size_t>(j) + 1, 0.0);
      const double x_last = static_cast<double>(i) / (i + j);
      const double y_last = static_cast<double>(j) / (i + j);
      const auto& with_x = next[static_cast<std::size_t>(i) - 1];  // p(i-1, j, .), shifted by j
      const auto& with_y = row[static_cast<std::size_t>(i)];       // p(i, j-1, .)
      for (std::size_t u = 0; u < with_x.size(); ++u) p[u + static_cast<std::size_t>(j)] += x_last * with_x[u];
      for (std::size_t u = 0; u < with_y.size(); ++u) p[u] += y_last * with_y[u];
      next[static_cast<std::size_t>(i)] = std::move(p);
    }
    row = std::move(next);
  }
  return row[static_cast<std::size_t>(m)];
}

// the mid-ranks of the pooled sample (1-based; tied values share the mean of their ranks)
// and the tie term sum(t^3 - t) over groups of t equal values
struct Ranks {
  std::vector<double> rank;
  double tie_term = 0.0;
};

Ranks mid_ranks(const std::vector<double>& pooled) {
  std::vector<std::size_t> order(pooled.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pooled[a] < pooled[b]; });
  Ranks r;
  r.rank.resize(pooled.size());
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start + 1;
    while (end < order.size() && pooled[order[end]] == pooled[order[start]]) ++end;
    const double shared = (static_cast<double>(start + 1) + static_cast<double>(end)) / 2.0;
    for (std::size_t k = start; k < end; ++k) r.rank[order[k]] = shared;
    const auto t = static_cast<double>(end - start);
    r.tie_term += t * t * t - t;
    start = end;
  }
  return r;
}

}  // namespace

double exact_u_cdf(int m, int n, double u) {
  if (m < 0 || n < 0) throw std::invalid_argument("sample sizes must not be negative");
  if (u < 0) return 0.0;
  const std::vector<double> p = exact_u_distribution(m, n);
  const auto last = std::min(p.size() - 1, static_cast<std::size_t>(std::floor(u)));
  double sum = 0.0;
  for (std::size_t k = 0; k <= last; ++k) sum += p[k];
  return std::min(sum, 1.0);
}

RankTest mann_whitney(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("the Mann-Whitney test needs two non-empty samples");
  std::vector<double> pooled = x;
  pooled.insert(pooled.end(), y.begin(), y.end());
  const Ranks ranks = mid_ranks(pooled);
  const auto m = static_cast<double>(x.size());
  const auto n = static_cast<double>(y.size());
  double rank_sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) rank_sum += ranks.rank[i];

  RankTest t;
  t.u = rank_sum - m * (m + 1.0) / 2.0;
  t.ties = ranks.tie_term > 0.0;
  const double centre = m * n / 2.0;
  if (!t.ties && x.size() < kExactBelow && y.size() < kExactBelow) {
    // the distribution is symmetric about m n / 2: twice the smaller tail
    t.method = PMethod::exact;
    const double tail = exact_u_cdf(static_cast<int>(x.size()), static_cast<int>(y.size()), std::min(t.u, m * n - t.u));
    t.p = std::min(1.0, 2.0 * tail);
    return t;
  }
  t.method = PMethod::normal;
  const double total = m + n;
  const double variance = m * n / 12.0 * ((total + 1.0) - ranks.tie_term / (total * (total - 1.0)));
  if (!(variance > 0.0)) {  // every value the same: nothing tells the samples apart
    t.p = 1.0;
    return t;
  }
  const double distance = std::max(0.0, std::fabs(t.u - centre) - 0.5);
  t.z = std::copysign(distance / std::sqrt(variance), t.u - centre);
  const boost::math::normal_distribution<double> standard;
  t.p = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, std::fabs(t.z))));
  return t;
}

std::string method_name(PMethod method) {
  return method == PMethod::exact ? "exact" : "normal approximation, tie-corrected";
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0.0;  // adjusted values never decrease along the sorted order
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double scaled = static_cast<double>(order.size() - k) * p[order[k]];
    running = std::max(running, std::min(1.0, scaled));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

}  // namespace adam::stats
