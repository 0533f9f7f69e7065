#pragma once
// run.json: what a run records besides its GA state, written after every iteration and
// read back when the run is resumed or reported. Only the times and the machine differ
// between a run and the same run resumed.

#include <optional>
#include <string>
#include <vector>

#include "core/machine.h"
#include "core/result.h"
#include "evo/evolution.h"
#include "sim/settings.h"

namespace adam::runs {

/// A baseline's fitness, measured under the run's settings.
struct BaselineResult {
  std::string name;
  double fitness = 0.0;  ///< m
  std::string failure;   ///< why its evaluation failed; empty when it did not
};

struct RunClock {
  std::string started;        ///< ISO 8601 UTC of the first start
  std::string ended;          ///< of the last session's end; empty while running
  double wall_seconds = 0.0;  ///< over all sessions
  int workers = 0;            ///< of the last session
  int sessions = 1;           ///< 1 + times the run was resumed
};

/// What sim::verify found for one robot of the hall of fame, at the end of the run.
struct FameVerdict {
  int rank = 0;                 ///< 1 is the best
  std::uint64_t id = 0;
  double fitness = 0.0;         ///< m, its fitness in the run
  bool robust = false;          ///< "robust" or "fragile" in run.json
  double worst_ratio = 0.0;     ///< sim::Verification::worst_ratio, in [0, 1]
  std::string worst_condition;  ///< the condition of the worst ratio
};

/// sim::verify of the run's robot of `rank` under the run's settings.
FameVerdict verify_fame(const evo::Individual& individual, int rank, const sim::Settings& settings);

/// verify_fame of the run's hall of fame (its kHallOfFame best), best first; nullopt when
/// an interrupt (core/interrupt.h) stopped it.
std::optional<std::vector<FameVerdict>> verify_hall_of_fame(const evo::Evolution& run, const sim::Settings& settings);

struct RunRecord {
  std::string config_name;  ///< the config file's stem ("demo")
  std::vector<BaselineResult> baselines;
  std::vector<FameVerdict> hall_of_fame;  ///< the hall of fame verified, best first; empty before the end
  RunClock clock;
  // what run.json says of who made it; written from this process and this machine
  std::string version;
  core::Machine machine;
};

/// run.json of `run` (its seed, counts, totals and best come from the state).
std::string run_json(const evo::Evolution& run, const RunRecord& record);

/// The record in run.json's `text`; `file` names it in messages.
core::Result<RunRecord> parse_run_json(const std::string& text, const std::string& file);

}  // namespace adam::runs
