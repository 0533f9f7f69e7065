#pragma once
// The summary page of an experiment (`adam summary`): everything it says, as plain data,
// and the function that fills its template (templates/summary.html). Paths are relative to
// the summary's folder; every string is HTML-escaped by the template engine.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "report/page.h"

namespace adam::report {

/// A variant and what its runs' final best fitness came to.
struct VariantFacts {
  std::string name;
  std::string colour;              ///< of its curve, box and cards
  std::vector<std::string> keys;   ///< "evolution.crossover_rate = 0", one per key it sets
  int runs = 0;
  double median = 0.0;             ///< m, of the final best
  double q1 = 0.0;                 ///< m, its quartiles
  double q3 = 0.0;
  double mean = 0.0;               ///< m, and the 95 % bootstrap interval of the mean
  double mean_lo = 0.0;
  double mean_hi = 0.0;
  double top = 0.0;                ///< m, the best run's
  std::uint64_t top_seed = 0;
  // the winners' bodies: medians over runs, and the share of each joint kind
  double modules = 0.0;
  double limbs = 0.0;
  double speed = 0.0;              ///< body lengths per second
  double rigid = 0.0;              ///< share of modules, in [0, 1]
  double elastic = 0.0;
  double powered = 0.0;
};

/// Two variants compared on their final best fitness.
struct Comparison {
  std::string a, b;
  double median_a = 0.0, median_b = 0.0;  ///< m
  double u = 0.0;                         ///< Mann–Whitney U of a
  double p = 1.0;                         ///< two-sided
  double p_holm = 1.0;                    ///< Holm-adjusted over all pairs
  std::string method;                     ///< "exact", "normal approximation, tie-corrected"
  double a12 = 0.5;                       ///< P(a's run beats b's)
  std::string magnitude;                  ///< of A12: negligible, small, medium, large
};

/// One run's winner and how the run went.
struct RunLine {
  std::string variant;
  std::string colour;
  std::uint64_t seed = 0;
  double best = 0.0;                ///< m
  int found = 0;                    ///< iteration the winner was found in
  int modules = 0, rigid = 0, elastic = 0, powered = 0, limbs = 0;
  double body_length = 0.0;         ///< m
  double speed = 0.0;               ///< body lengths per second
  std::string verdict;
  Picture still;                    ///< the winner at rest
  std::string report;               ///< href of the run's report; empty when it has none
  std::string movie;                ///< href of its best robot's movie; empty when none
  std::int64_t evaluations = 0;
  double wall_seconds = 0.0;
  double evaluations_per_second = 0.0;
  int workers = 0;
  int sessions = 1;
  std::string machine;
  std::string version;
  std::string folder;               ///< the run's folder, relative to the summary
};

struct SummaryData {
  std::string title;                ///< the experiment's name
  std::string task;                 ///< task_text of the runs' settings
  std::vector<VariantFacts> variants;
  std::vector<std::string> baselines;  ///< "caterpillar 0.568 m", as the runs measured them
  Picture curves_plot;
  Picture final_plot;
  std::vector<Comparison> comparisons;
  std::vector<RunLine> runs;        ///< by variant, then seed
  int resamples = 0;                ///< of the bootstrap
  std::string base_config;          ///< the first variant's config, as config.toml writes it
  std::vector<Link> downloads;
  std::string stylesheet;
  std::string generated;            ///< ISO 8601 UTC
  std::string generator;            ///< "adam 0.1.0"
};

/// The page: `page_template` (Mustache) filled with `data`; a diagnostic when the
/// template does not parse or render.
core::Result<std::string> render_summary_page(std::string_view page_template, const SummaryData& data);

}  // namespace adam::report
