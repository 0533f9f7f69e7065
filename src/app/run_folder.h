#pragma once
// The folder of one evolution run and the files in it:
//   config.toml      the config as run, every default written out
//   run.json         seed, version, machine, times, evaluations, baselines, best
//   log.csv          one row per iteration
//   failures.csv     every evaluation that failed (scored 0), and why
//   checkpoint.bin   the whole state, after every iteration (atomic)
//   best/            every new best robot as a script
//   hall_of_fame/    the ten best at the end
// Everything but the times is a function of the run's state, so a resumed run ends with
// the same files as one that never stopped. Every file is replaced atomically.

#include <cstdint>
#include <string>
#include <vector>

#include "app/baselines.h"
#include "core/result.h"
#include "evo/evolution.h"

namespace adam::app {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kConfigFile = "config.toml";
inline constexpr int kHallOfFame = 10;

/// Removes the temp files (core::write_file_atomic's) that a run killed while writing
/// left in `dir`, best/ and hall_of_fame/.
void remove_stale_temp_files(const std::string& dir);

/// Makes `dir` (and its parents) for a new run; refuses a folder that is not empty. The
/// config is the first file a run writes, so a folder without one holds no run.
core::Result<bool> create_run_folder(const std::string& dir);

/// log.csv: the header and one row per iteration; fitness columns exact.
std::string log_csv(const std::vector<evo::LogRow>& log);

/// failures.csv: iteration, id and reason of every failed evaluation.
std::string failures_csv(const std::vector<evo::Failure>& failures);

/// "best/0007_id000123.adam"
std::string best_file(const evo::NewBest& best);

/// The script of an evolved robot, named `name`, with what the run knows of it in the
/// header comment.
std::string robot_script(const robot::Robot& robot, const std::string& name, std::vector<std::string> comments);

/// Baseline fitness, measured under the run's settings.
struct BaselineResult {
  std::string name;
  double fitness = 0.0;
  std::string failure;
};

/// Timing and machine facts for run.json; the only things that differ between a run and
/// the same run resumed.
struct RunClock {
  std::string started;            ///< ISO 8601 UTC of the first start
  std::string ended;              ///< of the last write; empty while running
  double wall_seconds = 0.0;      ///< over all sessions
  double session_evaluations_per_second = 0.0;
  int workers = 0;
  int sessions = 1;
};

/// What a run folder records besides the GA state.
struct RunContext {
  std::string config_name;               ///< the config file's stem ("demo")
  double seconds = 0.0;                  ///< s, the timed phase that fitness measures
  std::vector<BaselineResult> baselines;
  RunClock clock;
};

/// `v` with leading zeros to `width` digits, so that file names sort by number.
std::string zero_padded(std::uint64_t v, int width);

/// The header line of a saved robot: "fitness F m: the distance covered in S s".
std::string fitness_line(double fitness, double seconds);

/// The script of the robot of rank `rank` (1 = best) of the final population.
std::string fame_script(const evo::Individual& ind, int rank, double seconds);

std::string run_json(const evo::Evolution& run, const RunContext& context);

/// Writes log.csv, the new-best scripts not yet written, run.json and the checkpoint,
/// each atomically (the checkpoint last). `final` also writes the hall of fame.
core::Result<bool> save_run(const std::string& dir, const evo::Evolution& run, const RunContext& context, bool final);

/// What run.json recorded besides the state (for a resumed run): the config name, the
/// baselines, the first start and the sessions so far.
core::Result<RunContext> read_context(const std::string& run_json_text, const std::string& file);

/// Now, as ISO 8601 UTC ("2026-12-12T10:20:25Z").
std::string utc_now();

}  // namespace adam::app
