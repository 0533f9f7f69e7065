#pragma once
// Percentile bootstrap confidence intervals of a mean, from a seeded resampler: the same
// values and seed give the same interval on every machine.
//
// For a curve (one row of values per run, a column per iteration), whole rows are
// resampled and every column uses the same resamples, so the band is the band of the
// mean curve: it is as smooth as the curves are, and the same width as the interval of
// any one column alone.

#include <cstdint>
#include <vector>

namespace adam::stats {

struct BootstrapOptions {
  int resamples = 2000;    ///< in [100, 1000000]
  double level = 0.95;     ///< of the interval, in (0, 1)
  std::uint64_t seed = 1;  ///< of the resampler
};

/// The mean and the bounds of its interval.
struct Interval {
  double estimate = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

/// Which of n members each resample draws: resample r is n indices in [0, n), drawn
/// with replacement from its own stream of `seed`.
class Resampler {
 public:
  Resampler(std::size_t n, std::uint64_t seed) : m_n(n), m_seed(seed) {}
  std::vector<std::size_t> draw(int resample) const;

 private:
  std::size_t m_n;
  std::uint64_t m_seed;
};

/// The interval of the mean of every column of `rows` (each row one member, all of
/// one length); an empty input gives an empty band, a single row a band of no width.
/// Throws std::invalid_argument for rows of different lengths or options out of range.
std::vector<Interval> bootstrap_mean_band(const std::vector<std::vector<double>>& rows,
                                          const BootstrapOptions& options = {});

/// The interval of the mean of one sample.
Interval bootstrap_mean(const std::vector<double>& values, const BootstrapOptions& options = {});

}  // namespace adam::stats
