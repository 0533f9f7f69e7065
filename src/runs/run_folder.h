#pragma once
// The folder of one evolution run (run_files.h names its files): its only writer and its
// only reader. Everything but the times is a function of the run's state, so a resumed
// run ends with the same files as one that never stopped. Every file is replaced
// atomically, the checkpoint last.

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "evo/evolution.h"
#include "runs/config.h"
#include "runs/run_lock.h"
#include "runs/run_record.h"

namespace adam::runs {

/// Removes the temp files (core::write_file_atomic's) that a run killed while writing
/// left in `dir`, best/ and hall_of_fame/.
void remove_stale_temp_files(const std::string& dir);

/// Makes `dir` (and its parents) for a new run, locks it and writes its config.toml;
/// refuses a folder that holds anything but such temp files. The config is the first file
/// a run writes, so a folder without one holds no run. The lock is the caller's to hold.
core::Result<RunLock> create_run_folder(const std::string& dir, const RunConfig& config);

/// log.csv: the header and one row per iteration; fitness columns exact.
std::string log_csv(const std::vector<evo::LogRow>& log);

/// failures.csv: iteration, id and reason of every failed evaluation.
std::string failures_csv(const std::vector<evo::Failure>& failures);

/// Writes failures.csv, log.csv, the new-best scripts not yet written, run.json and the
/// checkpoint; `final` also writes the hall of fame. `seconds` is the timed phase the
/// fitness measures, for the scripts' header lines.
core::Result<bool> save_run(const std::string& dir, const evo::Evolution& run, const RunRecord& record,
                            double seconds, bool final);

/// A run folder read back.
struct RunFolder {
  std::string dir;
  std::string config_text;            ///< config.toml as it stands
  RunConfig config;
  std::string record_text;            ///< run.json as it stands; empty without a checkpoint
  RunRecord record;
  std::optional<evo::Evolution> run;  ///< from checkpoint.bin; empty when the run has none yet
};

enum class Need {
  config,      ///< config.toml; run.json and the checkpoint when both are there (resuming)
  population,  ///< all three, and an evaluated population (reporting)
};

/// Reads `dir`; a diagnostic names the file that is missing or broken, or the keys in which
/// config.toml differs from the config the checkpoint was made with.
core::Result<RunFolder> read_run_folder(const std::string& dir, Need need);

}  // namespace adam::runs
