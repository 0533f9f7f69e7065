#pragma once
// The names of the files in a run folder, in one place:
//   config.toml      the config as run, every default written out
//   run.json         the run's record: seed, version, machine, times, evaluations, baselines, best
//   log.csv          one row per iteration
//   failures.csv     every evaluation that failed (scored 0), and why
//   checkpoint.bin   the whole state, after every iteration (atomic)
//   best/            every new best robot as a script
//   hall_of_fame/    the ten best at the end
//   report/          the HTML report (adam report)
// and in an experiment's folder (experiment_folder.h):
//   experiment.toml  the experiment as run: the base config, the variants, the seeds
//   runs/            one run folder per variant and seed: runs/<variant>/seed-<seed>/
//   summary/         the summary of its runs (adam summary): index.html, summary.csv, curves.csv

#include <cstdint>
#include <string>

namespace adam::runs {

inline constexpr const char* kConfigFile = "config.toml";
inline constexpr const char* kRecordFile = "run.json";
inline constexpr const char* kLogFile = "log.csv";
inline constexpr const char* kFailuresFile = "failures.csv";
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kBestDir = "best";
inline constexpr const char* kHallOfFameDir = "hall_of_fame";
inline constexpr const char* kReportDir = "report";
inline constexpr int kHallOfFame = 10;  ///< robots in hall_of_fame/
/// the hall-of-fame robots, best first, whose dossiers a report makes unless told
/// otherwise: all of them (docs/performance.md has what that costs)
inline constexpr int kDossiersByDefault = kHallOfFame;
inline constexpr const char* kExperimentFile = "experiment.toml";
inline constexpr const char* kRunsDir = "runs";
inline constexpr const char* kSummaryDir = "summary";
inline constexpr const char* kSummaryFile = "summary.csv";
inline constexpr const char* kCurvesFile = "curves.csv";

/// `v` with leading zeros to `width` digits, so that file names sort by number.
std::string zero_padded(std::uint64_t v, int width);

/// "best/0007_id000123.adam": the new best found in `iteration`.
std::string best_file(int iteration, std::uint64_t id);

/// "hall_of_fame/01_id000123.adam": rank 1 is the best.
std::string fame_file(int rank, std::uint64_t id);

/// "runs/mutation-only/seed-3": the run of a variant (its folder name) and a seed.
std::string experiment_run(const std::string& variant_folder, std::uint64_t seed);

}  // namespace adam::runs
