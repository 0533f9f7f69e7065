#include "stats/bootstrap.h"

#include <stdexcept>

#include "core/rng.h"
#include "stats/describe.h"

namespace adam::stats {

std::vector<std::size_t> Resampler::draw(int resample) const {
  core::Rng rng(core::derive_seed({m_seed, static_cast<std::uint64_t>(resample)}));
  std::vector<std::size_t> picks(m_n);
  for (auto& p : picks) p = static_cast<std::size_t>(rng.below(m_n));
  return picks;
}

std::vector<Interval> bootstrap_mean_band(const std::vector<std::vector<double>>& rows,
                                          const BootstrapOptions& options) {
  if (options.resamples < 100 || options.resamples > 1000000)
    throw std::invalid_argument("bootstrap resamples " + std::to_string(options.resamples) + " outside [100, 1000000]");
  if (!(options.level > 0.0 && options.level < 1.0))
    throw std::invalid_argument("bootstrap level outside (0, 1)");
  if (rows.empty()) return {};
  const std::size_t columns = rows.front().size();
  for (const auto& r : rows)
    if (r.size() != columns) throw std::invalid_argument("bootstrap rows of different lengths");

  // means[c][r]: column c's mean in resample r
  const Resampler resampler(rows.size(), options.seed);
  std::vector<std::vector<double>> means(columns, std::vector<double>(static_cast<std::size_t>(options.resamples)));
  std::vector<double> sum(columns);
  for (int r = 0; r < options.resamples; ++r) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (const std::size_t pick : resampler.draw(r))
      for (std::size_t c = 0; c < columns; ++c) sum[c] += rows[pick][c];
    for (std::size_t c = 0; c < columns; ++c)
      means[c][static_cast<std::size_t>(r)] = sum[c] / static_cast<double>(rows.size());
  }

  const double tail = (1.0 - options.level) / 2.0;
  std::vector<Interval> band(columns);
  std::vector<double> column(rows.size());
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t i = 0; i < rows.size(); ++i) column[i] = rows[i][c];
    band[c] = {mean(column), quantile(means[c], tail), quantile(means[c], 1.0 - tail)};
  }
  return band;
}

Interval bootstrap_mean(const std::vector<double>& values, const BootstrapOptions& options) {
  std::vector<std::vector<double>> rows;
  for (const double v : values) rows.push_back({v});
  const auto band = bootstrap_mean_band(rows, options);
  if (band.empty()) throw std::invalid_argument("the bootstrap needs a non-empty sample");
  return band.front();
}

}  // namespace adam::stats
