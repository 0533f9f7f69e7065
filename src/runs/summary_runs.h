#pragma once
// The runs a summary compares (`adam summary`), and its two tables. Runs come from
// experiment folders, whose experiment.toml names each run's variant, or from run folders,
// grouped by the name of the config they were run from (run.json's "config"). Every run
// must be finished; the runs of a variant may differ only in their seed (and the count of
// workers, which changes no result), and a run of an experiment must have the config its
// variant gives it. A problem is a diagnostic naming the folder and the key.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "evo/run_log.h"
#include "robot/assemble.h"
#include "robot/module.h"
#include "robot/robot.h"
#include "runs/config.h"
#include "runs/run_record.h"

namespace adam::runs {

/// The verdict of a run that records none (summary.csv's verdict column).
inline constexpr const char* kNotVerified = "not verified";

/// The body of a robot, as the summary compares winners.
struct Morphology {
  int modules = 0;
  std::array<int, robot::kKindCount> kinds{};  ///< modules by joint kind, indexed by robot::Kind
  int limbs = 0;                               ///< free ends: modules joined to one other only (a chain has two)
  double body_length = 0.0;                    ///< m, the longer side of its footprint at rest
};

Morphology morphology(const robot::Robot& robot, const robot::Geometry& geometry);

/// What the summary uses of one finished run.
struct RunDigest {
  std::string dir;               ///< the run's folder, as found
  std::uint64_t seed = 0;
  RunConfig config;
  RunRecord record;
  std::vector<evo::LogRow> log;  ///< one row per iteration, 0 first
  std::uint64_t best_id = 0;
  double best = 0.0;             ///< m, the final best fitness
  int best_found = 0;            ///< the iteration it was found in
  robot::Robot winner;           ///< the final best robot
  Morphology body;               ///< the winner's
  double speed = 0.0;            ///< the winner's, in body lengths per second of the timed phase
  std::int64_t evaluations = 0;
  int iterations = 0;
  std::string verdict = kNotVerified;  ///< of `adam verify` on the winner: "robust", "fragile" or kNotVerified
};

struct VariantRuns {
  std::string name;
  std::vector<std::string> keys;  ///< the keys it sets (an experiment's), or those its config differs in from the others'
  RunConfig config;               ///< of its runs, the first run's seed
  std::vector<RunDigest> runs;    ///< ascending seed
};

struct SummaryRuns {
  std::string title;                 ///< the experiment's name, or the variants' names
  std::vector<VariantRuns> variants; ///< in the order found
  std::vector<std::string> experiment_files;  ///< experiment.toml of each experiment folder read
};

/// Reads and checks the runs of `dirs`: experiment folders and run folders, in any mix.
core::Result<SummaryRuns> read_summary_runs(const std::vector<std::string>& dirs);

/// summary.csv: a header and one row per run (variant, seed, best, evaluations, wall
/// time, the winner's body and speed, the verdict, the run's folder relative to `from`).
std::string summary_csv(const SummaryRuns& runs, const std::string& from);

/// curves.csv, long format: one row per run and iteration (variant, seed, iteration,
/// evaluations, best, median, mean), exact.
std::string curves_csv(const SummaryRuns& runs);

/// `text` as one CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace adam::runs
