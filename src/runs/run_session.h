#pragma once
// A run in progress: its folder, its state and its record, every step saved as it is made
// (run_folder.h), so that the run can stop at any moment and be resumed to the same files.
// A session holds its folder's lock (run_lock.h) and binds the checkpoint to the config.
// `adam evolve` drives one session; `adam experiment` several side by side.
//
//   auto s = RunSession::start(dir, config, "demo");      // or RunSession::resume(dir, ...)
//   if (s->needs_baselines()) s->set_baselines(*measure_baselines(s->config(), evaluator));
//   while (!s->evolution().finished()) s->step(evaluator);
//   s->finish();

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "evo/evaluator.h"
#include "evo/evolution.h"
#include "runs/config.h"
#include "runs/run_lock.h"
#include "runs/run_record.h"

namespace adam::runs {

class RunSession {
 public:
  /// A new run in `dir` (create_run_folder), named `name` in its record.
  static core::Result<RunSession> start(const std::string& dir, const RunConfig& config, const std::string& name);

  /// The run in `dir`, from its checkpoint; a run stopped before its first checkpoint
  /// starts over, named `name`. A folder that another process works in, or whose
  /// config.toml differs from the one its checkpoint was made with, is refused.
  static core::Result<RunSession> resume(const std::string& dir, const std::string& name);

  const std::string& dir() const { return m_dir; }
  const RunConfig& config() const { return m_config; }
  const RunRecord& record() const { return m_record; }
  evo::Evolution& evolution() { return m_run; }
  const evo::Evolution& evolution() const { return m_run; }

  /// True until the run has baselines: a new run, or one that starts over.
  bool needs_baselines() const { return m_record.baselines.empty(); }
  void set_baselines(std::vector<BaselineResult> baselines) { m_record.baselines = std::move(baselines); }

  /// The hall of fame verified (verify_fame), for run.json; finish() writes it.
  void set_hall_of_fame(std::vector<FameVerdict> verdicts) { m_record.hall_of_fame = std::move(verdicts); }

  /// Verifies the run's hall of fame under its settings (runs::verify_hall_of_fame) and
  /// keeps the verdicts for finish(); how many are robust (of record().hall_of_fame), or
  /// nullopt when an interrupt stopped it, which keeps nothing.
  std::optional<int> verify_hall_of_fame();

  /// The evaluators this session uses, for run.json.
  void set_workers(int workers) { m_record.clock.workers = workers; }

  /// One step (the first population first), then the run's files saved; when saving
  /// fails the files are as the previous step left them.
  core::Result<bool> step(evo::Evaluator& evaluator);

  /// The files of the finished run: the hall of fame, and its end in run.json.
  core::Result<bool> finish();

  /// Finished, and its last files written (run.json has its end).
  bool complete() const { return m_run.finished() && !m_record.clock.ended.empty(); }

  double session_seconds() const;
  std::int64_t session_evaluations() const { return m_session_evaluations; }

 private:
  RunSession(std::string dir, RunConfig config, evo::Evolution run, RunRecord record, RunLock lock);
  core::Result<bool> save(bool final);

  std::string m_dir;
  RunConfig m_config;
  evo::Evolution m_run;
  RunRecord m_record;
  double m_wall_before = 0.0;  ///< s, of the sessions before this one
  std::chrono::steady_clock::time_point m_start;
  std::int64_t m_session_evaluations = 0;
  std::unique_ptr<RunLock> m_lock;  ///< held for the session's life (a pointer keeps it movable)
};

/// The baselines' distances under `config`'s settings, evaluated by `evaluator`.
core::Result<std::vector<BaselineResult>> measure_baselines(const RunConfig& config, evo::Evaluator& evaluator);

}  // namespace adam::runs
