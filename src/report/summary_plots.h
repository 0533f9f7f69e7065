#pragma once
// The plots of an experiment's summary: each variant's mean best fitness per iteration
// with its confidence band, and every run's final best as a box plot per variant.

#include <string>
#include <vector>

#include "report/box_plot.h"
#include "report/run_plots.h"
#include "stats/bootstrap.h"

namespace adam::report {

/// A variant's mean curve and the interval about it, one per iteration.
struct VariantCurve {
  std::string name;
  std::string colour;
  std::vector<double> iterations;
  std::vector<stats::Interval> band;  ///< (niteration)
};

/// The mean best fitness per iteration of each variant, its band shaded, and the baselines
/// as dashed lines.
Plot curves_plot(const std::vector<VariantCurve>& curves, const std::vector<BaselineLine>& baselines);

/// Every run's final best, a box and points per variant, and the baselines.
Plot final_best_plot(const std::vector<BoxGroup>& groups, const std::vector<BaselineLine>& baselines);

}  // namespace adam::report
