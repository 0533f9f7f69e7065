#pragma once
// The Mann–Whitney U test (Wilcoxon rank-sum test) of two independent samples, two-sided:
// is a value of one sample as likely to be above a value of the other as below it?
//
// U counts the pairs (x_i, y_j) with x_i > y_j, a tie counting one half. Small samples
// without ties get the exact p-value from U's distribution under the null hypothesis (every
// ordering of the pooled values equally likely); ties, or a sample of kExactBelow values or
// more, get the normal approximation with the tie correction of the variance and a
// continuity correction of 1/2, as R's wilcox.test does.

#include <string>
#include <vector>

namespace adam::stats {

/// Both samples shorter than this, and no ties: the exact p-value.
inline constexpr std::size_t kExactBelow = 50;

enum class PMethod { exact, normal };

struct RankTest {
  double u = 0.0;       ///< U of the first sample, in [0, m n]
  double p = 1.0;       ///< two-sided p-value, in (0, 1]
  PMethod method = PMethod::exact;
  double z = 0.0;       ///< the normal deviate (normal method; 0 for the exact one)
  bool ties = false;    ///< some value occurs in both samples or twice in one
};

/// The test of `x` against `y`; both must be non-empty (std::invalid_argument otherwise).
RankTest mann_whitney(const std::vector<double>& x, const std::vector<double>& y);

/// P(U <= u) for samples of `m` and `n` values without ties under the null hypothesis.
double exact_u_cdf(int m, int n, double u);

/// "exact" or "normal approximation, tie-corrected", for a table.
std::string method_name(PMethod method);

/// Holm's step-down adjustment of `p` (each p-value of a family of tests), so that
/// rejecting every adjusted value below α keeps the family-wise error rate at α.
std::vector<double> holm_adjusted(const std::vector<double>& p);

}  // namespace adam::stats
