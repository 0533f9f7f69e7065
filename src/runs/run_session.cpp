#include "runs/run_session.h"

#include <algorithm>
#include <filesystem>

#include "runs/baselines.h"
#include "runs/run_folder.h"

namespace adam::runs {

using Clock = std::chrono::steady_clock;

RunSession::RunSession(std::string dir, RunConfig config, evo::Evolution run, RunRecord record, RunLock lock)
    : m_dir(std::move(dir)), m_config(std::move(config)), m_run(std::move(run)), m_record(std::move(record)),
      m_start(Clock::now()), m_lock(std::make_unique<RunLock>(std::move(lock))) {
  m_wall_before = m_run.log().empty() ? 0.0 : m_run.log().back().wall_seconds;
  m_run.set_context(write_config(m_config));  // the checkpoint belongs to this config
}

core::Result<RunSession> RunSession::start(const std::string& dir, const RunConfig& config, const std::string& name) {
  auto run = evo::Evolution::create(config.evolution, config.seed);
  if (!run) return run.diagnostics();
  auto lock = create_run_folder(dir, config);
  if (!lock) return lock.diagnostics();
  RunRecord record;
  record.config_name = name;
  record.clock.started = core::utc_now();
  return RunSession(dir, config, std::move(run).value(), std::move(record), std::move(lock).value());
}

core::Result<RunSession> RunSession::resume(const std::string& dir, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return core::error_at(dir, 0, 0, "holds no run to resume (no such folder)");
  auto lock = RunLock::acquire(dir);
  if (!lock) return lock.diagnostics();
  remove_stale_temp_files(dir);
  auto folder = read_run_folder(dir, Need::config);
  if (!folder) return folder.diagnostics();
  if (folder->run) {
    RunRecord record = folder->record;
    ++record.clock.sessions;
    return RunSession(dir, folder->config, std::move(*folder->run), std::move(record), std::move(lock).value());
  }
  // stopped before its first checkpoint: start over
  auto run = evo::Evolution::create(folder->config.evolution, folder->config.seed);
  if (!run) return run.diagnostics();
  RunRecord record;
  record.config_name = name;
  record.clock.started = core::utc_now();
  return RunSession(dir, folder->config, std::move(run).value(), std::move(record), std::move(lock).value());
}

double RunSession::session_seconds() const { return std::chrono::duration<double>(Clock::now() - m_start).count(); }

core::Result<bool> RunSession::save(bool final) {
  m_record.clock.wall_seconds = m_wall_before + session_seconds();
  m_record.clock.ended = final ? core::utc_now() : "";
  return save_run(m_dir, m_run, m_record, m_config.simulation.seconds, final);
}

core::Result<bool> RunSession::step(evo::Evaluator& evaluator) {
  const std::int64_t before = m_run.state().evaluations;
  if (!m_run.initialized()) m_run.initialize(evaluator);
  else m_run.step(evaluator);
  m_session_evaluations += m_run.state().evaluations - before;
  m_run.set_wall_seconds(m_wall_before + session_seconds());
  return save(false);
}

core::Result<bool> RunSession::finish() { return save(true); }

std::optional<int> RunSession::verify_hall_of_fame() {
  auto verdicts = runs::verify_hall_of_fame(m_run, m_config.simulation);
  if (!verdicts) return std::nullopt;
  const auto robust = std::count_if(verdicts->begin(), verdicts->end(), [](const FameVerdict& v) { return v.robust; });
  m_record.hall_of_fame = std::move(verdicts).value();
  return static_cast<int>(robust);
}

core::Result<std::vector<BaselineResult>> measure_baselines(const RunConfig& config, evo::Evaluator& evaluator) {
  auto baselines = load_baselines(config.evolution.geometry);
  if (!baselines) return baselines.diagnostics();
  std::vector<robot::Robot> robots;
  for (const auto& b : *baselines) robots.push_back(b.robot);
  auto results = evaluator.evaluate(robots);
  // scored as a child that would rank among the best is, so that the two compare
  if (config.evolution.verify_top > 0) {
    const auto reference = evaluator.evaluate_reference(robots);
    for (std::size_t i = 0; i < results.size(); ++i)
      results[i] = evo::judged_agreement(evo::least_of(results[i], reference[i]), config.evolution.verify_agreement);
  }
  std::vector<BaselineResult> out;
  for (std::size_t i = 0; i < results.size(); ++i) out.push_back({(*baselines)[i].name, results[i].fitness, results[i].failure});
  return out;
}

}  // namespace adam::runs
