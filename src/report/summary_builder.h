#pragma once
// `adam summary`: the summary of an experiment's runs (runs/summary_runs.h reads and
// checks them), written into a staged folder that then replaces DIR: the page, its plots,
// each winner's still (copied from its run's report, or drawn when the run has none),
// summary.csv, curves.csv and the experiment files. The runs' reports are not rebuilt.

#include <string>

#include "core/result.h"
#include "runs/summary_runs.h"

namespace adam::report {

inline constexpr int kBootstrapResamples = 2000;

struct MadeSummary {
  std::string index;    ///< path of index.html
  int drawn = 0;        ///< stills drawn because a run had no report
};

/// Writes the summary of `runs` into `dir`; on failure a previous summary there stays.
core::Result<MadeSummary> make_summary(const runs::SummaryRuns& runs, const std::string& dir);

}  // namespace adam::report
