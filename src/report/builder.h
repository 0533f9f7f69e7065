#pragma once
// `adam report RUN_DIR`: the HTML report of a run, rebuilt from the run folder alone. It
// simulates the best robot again for its movie, makes the dossiers of the hall of fame's
// best and their race, draws the stills, writes the plots, the page and copies of the
// run's files into a staged folder, then puts it in place of RUN/report.

#include <string>

#include "core/result.h"
#include "runs/run_files.h"

namespace adam::report {

struct MadeReport {
  std::string index;           ///< path of index.html
  double movie_seconds = 0.0;  ///< s, length of the best robot's movie
  core::Diagnostics notes;     ///< warnings, e.g. that the new simulation differs from the run's
  int dossiers = 0;            ///< dossiers made
  int dossier_workers = 0;     ///< worker processes that made them; 0: the report's own
};

struct ReportOptions {
  bool timelapse = true;  ///< film the new bests one after the other (timelapse.mp4)
  /// the first this many robots of the hall of fame get a dossier, in [0, runs::kHallOfFame];
  /// at 0 there is no race (race.mp4) of the best of them either
  int dossiers = runs::kDossiersByDefault;
};

/// Writes RUN_DIR/report/; on failure the previous report (or none) is left in place.
core::Result<MadeReport> make_report(const std::string& run_dir, const ReportOptions& options = {});

}  // namespace adam::report
