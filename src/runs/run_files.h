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

/// `v` with leading zeros to `width` digits, so that file names sort by number.
std::string zero_padded(std::uint64_t v, int width);

/// "best/0007_id000123.adam": the new best found in `iteration`.
std::string best_file(int iteration, std::uint64_t id);

/// "hall_of_fame/01_id000123.adam": rank 1 is the best.
std::string fame_file(int rank, std::uint64_t id);

}  // namespace adam::runs
