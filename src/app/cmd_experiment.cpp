// adam experiment EXP.toml: every (variant, seed) of an experiment as an ordinary run
// folder under the experiment's folder, then the reports and the summary.
//
// The runs go in seed-major order (seed 1 of every variant, then seed 2, ...), so that an
// experiment stopped early has as many seeds of each variant. Several runs go side by side,
// enough that their batches together give every worker at least two robots; each round
// evaluates the next batch of every run going as one batch, so no worker waits for the
// last robot of a small batch. Each run is still an ordinary deterministic run: its files
// do not depend on which runs went beside it, nor on the number of workers or ranks.
// Variants whose simulation settings (or worker time limit) differ cannot share worker
// processes, which know one set of settings: they run one set after the other.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <stdexcept>

#include "app/commands.h"
#include "app/evaluation.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "core/numbers.h"
#include "runs/experiment_folder.h"
#include "runs/run_files.h"
#include "runs/run_session.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

int fail(std::ostream& err, const core::Diagnostics& d) {
  err << core::format_all(d);
  return kExitInvalid;
}

// a run's next batch, read by a dry step: evo's runs change nothing when their evaluator
// throws (evolution.h), so this one keeps the robots it is given and throws
class BatchReader final : public evo::Evaluator {
 public:
  struct Taken {};
  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override {
    m_robots = robots;
    throw Taken{};
  }
  std::vector<robot::Robot> take(evo::Evolution& run) {
    try {
      if (!run.initialized()) run.initialize(*this);
      else run.step(*this);
    } catch (const Taken&) {
      return std::move(m_robots);
    }
    throw std::logic_error("a run stepped without evaluating a batch");
  }

 private:
  std::vector<robot::Robot> m_robots;
};

// the results of a batch evaluated beforehand, handed to the step that asks for it
class EvaluatedBatch final : public evo::Evaluator {
 public:
  EvaluatedBatch(const std::vector<robot::Robot>& robots, std::vector<evo::Evaluation> results)
      : m_robots(robots), m_results(std::move(results)) {}
  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override {
    if (robots != m_robots) throw std::logic_error("a run asked for another batch than its dry step read");
    return m_results;
  }

 private:
  const std::vector<robot::Robot>& m_robots;
  std::vector<evo::Evaluation> m_results;
};

// one (variant, seed) of the experiment
struct Job {
  const runs::Variant* variant = nullptr;
  std::uint64_t seed = 0;
  std::string dir;
  std::string label;  // "mutation-only/seed-3"
};

std::string baseline_text(const std::vector<runs::BaselineResult>& baselines) {
  std::string text;
  for (const auto& b : baselines) text += (text.empty() ? "" : ", ") + b.name + " " + core::format_fixed(b.fitness, 3) + " m";
  return text;
}

// the settings that worker processes are made for: variants that agree on them share them
std::string pool_key(const runs::RunConfig& c) {
  std::string key = core::format_double(c.evolution.worker_time_limit);
  for (const auto& v : runs::config_values(c))
    if (v.key.rfind("simulation.", 0) == 0) key += " " + core::format_double(v.value);
  return key;
}

// "evolution.population is 30": the first key in which `found` is not `wanted` (the
// worker count changes no result); empty when there is none
std::string differing(const runs::RunConfig& found, const runs::RunConfig& wanted) {
  if (found.seed != wanted.seed) return "seed is " + std::to_string(found.seed);
  const auto a = runs::config_values(found);
  const auto b = runs::config_values(wanted);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].value != b[i].value && a[i].key != "evolution.workers")
      return a[i].key + " is " + runs::toml_number(a[i].value, a[i].integer);
  return "";
}

// "1 variant", "2 variants"
std::string count(std::size_t n, const std::string& what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }

class ExperimentRunner {
 public:
  ExperimentRunner(std::string dir, runs::Experiment experiment, const ExperimentOptions& options, std::ostream& err)
      : m_dir(std::move(dir)), m_experiment(std::move(experiment)), m_err(err),
        m_progress(err, ::isatty(STDERR_FILENO) != 0, options.quiet), m_start(std::chrono::steady_clock::now()) {
    for (const std::uint64_t seed : m_experiment.seeds)
      for (const auto& v : m_experiment.variants)
        m_jobs.push_back({&v, seed, runs::experiment_run_dir(m_dir, v, seed), v.folder + "/seed-" + std::to_string(seed)});
    for (const auto& j : m_jobs) m_planned += static_cast<std::int64_t>(j.variant->config.evolution.population) *
                                              (j.variant->config.evolution.iterations + 1);
  }

  // every run, one set of settings after the other
  int run(EvaluationFarm& farm) {
    std::vector<std::string> keys;
    std::map<std::string, std::vector<const Job*>> groups;
    for (const auto& j : m_jobs) {
      const std::string key = pool_key(j.variant->config);
      if (!groups.count(key)) keys.push_back(key);
      groups[key].push_back(&j);
    }
    m_progress.say("experiment " + m_experiment.name + " in " + m_dir + ": " + count(m_experiment.variants.size(), "variant") +
                   " \u00d7 " + count(m_experiment.seeds.size(), "seed") + " = " + count(m_jobs.size(), "run"));
    InterruptGuard interrupt;
    for (const auto& key : keys) {
      const std::vector<const Job*>& group = groups[key];
      const int code = farm.run(group.front()->variant->config, [&](evo::Evaluator& evaluator, int workers) {
        return run_group(group, evaluator, workers);
      });
      if (code != kExitOk) return code;
    }
    m_progress.finish();
    return kExitOk;
  }

  const std::vector<Job>& jobs() const { return m_jobs; }

 private:
  struct Going {
    const Job* job;
    runs::RunSession session;
  };

  int stopped(const core::Diagnostics& d) {
    m_progress.finish();
    m_err << core::format_all(d) << "adam: the experiment stopped; the checkpoints in " << m_dir
          << " are intact: resume with 'adam experiment --resume " << m_dir << "'\n";
    return kExitInvalid;
  }

  // the run's session, new or resumed; none when the run was complete already
  core::Result<std::optional<runs::RunSession>> open(const Job& job, evo::Evaluator& evaluator) {
    const runs::RunConfig config = runs::run_config(*job.variant, job.seed);
    std::error_code ec;
    auto session = fs::exists(job.dir + "/" + runs::kConfigFile, ec)
                       ? runs::RunSession::resume(job.dir, job.variant->name)
                       : runs::RunSession::start(job.dir, config, job.variant->name);
    if (!session) return session.diagnostics();
    if (auto differs = differing(session->config(), config); !differs.empty())
      return core::Diagnostics{core::error_at(job.dir + "/" + runs::kConfigFile, 0, 0,
                                              differs + ", but variant '" + job.variant->name + "' of " + m_dir + "/" +
                                                  runs::kExperimentFile + " gives this run another: it is not this "
                                                  "experiment's run")};
    if (session->complete()) {
      m_done_evaluations += session->evolution().state().evaluations;
      ++m_complete;
      return std::optional<runs::RunSession>();
    }
    if (session->needs_baselines()) {
      if (m_baselines.empty()) {
        auto measured = runs::measure_baselines(config, evaluator);
        if (!measured) return measured.diagnostics();
        m_baselines = std::move(measured).value();
        m_progress.say("baselines: " + baseline_text(m_baselines));
      }
      session->set_baselines(m_baselines);
    }
    return std::optional<runs::RunSession>(std::move(session).value());
  }

  core::Result<bool> finish(Going& g) {
    if (auto f = g.session.finish(); !f) return f;
    ++m_complete;
    m_done_evaluations += g.session.evolution().state().evaluations;
    m_progress.say("done " + g.job->label + ": best " + core::format_fixed(g.session.evolution().best().fitness, 3) +
                   " m (" + std::to_string(m_complete) + " of " + std::to_string(m_jobs.size()) + " runs)");
    return true;
  }

  // more runs of the group going until their batches give every worker two robots
  core::Result<bool> fill(const std::vector<const Job*>& group, std::size_t& next, std::vector<Going>& going,
                          evo::Evaluator& evaluator, int workers) {
    int robots = 0;
    for (const auto& g : going) robots += g.session.config().evolution.population;
    while (next < group.size() && (going.empty() || robots < 2 * workers)) {
      const Job& job = *group[next++];
      auto session = open(job, evaluator);
      if (!session) return session.diagnostics();
      if (!*session) continue;
      going.push_back({&job, std::move(**session)});
      going.back().session.set_workers(workers);
      if (going.back().session.evolution().finished()) {  // ended but for its last files
        if (auto f = finish(going.back()); !f) return f;
        going.pop_back();
        continue;
      }
      robots += going.back().session.config().evolution.population;
    }
    return true;
  }

  // the runs of one set of settings, side by side on `evaluator`
  int run_group(const std::vector<const Job*>& group, evo::Evaluator& evaluator, int workers) {
    m_baselines.clear();
    std::size_t next = 0;
    std::vector<Going> going;
    if (auto f = fill(group, next, going, evaluator, workers); !f) return stopped(f.diagnostics());
    while (!going.empty()) {
      // 1. one round: every run's next batch, evaluated as one
      std::vector<std::vector<robot::Robot>> batches;
      std::vector<robot::Robot> all;
      for (auto& g : going) {
        batches.push_back(BatchReader().take(g.session.evolution()));
        all.insert(all.end(), batches.back().begin(), batches.back().end());
      }
      const std::vector<evo::Evaluation> results = evaluator.evaluate(all);
      m_session_evaluations += static_cast<std::int64_t>(all.size());
      auto from = results.begin();
      for (std::size_t k = 0; k < going.size(); ++k) {
        const auto to = from + static_cast<std::ptrdiff_t>(batches[k].size());
        EvaluatedBatch batch(batches[k], {from, to});
        from = to;
        if (auto saved = going[k].session.step(batch); !saved) return stopped(saved.diagnostics());
      }
      // 2. the runs that ended make room for the next ones
      for (auto g = going.begin(); g != going.end();) {
        if (!g->session.evolution().finished()) {
          ++g;
          continue;
        }
        if (auto f = finish(*g); !f) return stopped(f.diagnostics());
        g = going.erase(g);
      }
      if (InterruptGuard::interrupted()) {
        show(going);
        m_progress.finish();
        m_err << "adam: interrupted; every run's checkpoint is saved. Resume with:\n  adam experiment --resume " << m_dir
              << "\n";
        return 128 + InterruptGuard::signal_number();
      }
      if (auto f = fill(group, next, going, evaluator, workers); !f) return stopped(f.diagnostics());
      show(going);
    }
    return kExitOk;
  }

  // "runs 3/20 done, 2 going  evaluations 1 234/8 080  41.2 evals/s  ETA 4m12s"
  void show(const std::vector<Going>& going) {
    std::int64_t done = m_done_evaluations;
    for (const auto& g : going) done += g.session.evolution().state().evaluations;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const double rate = seconds > 0 ? static_cast<double>(m_session_evaluations) / seconds : 0.0;
    const double eta = rate > 0 ? static_cast<double>(std::max<std::int64_t>(0, m_planned - done)) / rate : 0.0;
    m_progress.show("runs " + std::to_string(m_complete) + "/" + std::to_string(m_jobs.size()) + " done, " +
                    std::to_string(going.size()) + " going  evaluations " + std::to_string(done) + "/" +
                    std::to_string(m_planned) + "  " + core::format_fixed(rate, 1) + " evals/s  ETA " +
                    Progress::duration(eta));
  }

  std::string m_dir;
  runs::Experiment m_experiment;
  std::ostream& m_err;
  Progress m_progress;
  std::vector<Job> m_jobs;
  std::chrono::steady_clock::time_point m_start;
  std::vector<runs::BaselineResult> m_baselines;  ///< of the current set of settings
  std::int64_t m_planned = 0;                     ///< evaluations of the whole experiment
  std::int64_t m_done_evaluations = 0;            ///< of the complete runs
  std::int64_t m_session_evaluations = 0;         ///< made by this command
  int m_complete = 0;
};

// "out/x/" as "out/x", so that the runs' folders read well in messages
std::string folder(const std::string& dir) {
  const fs::path clean = fs::path(dir).lexically_normal();
  return (clean.filename().empty() ? clean.parent_path() : clean).string();
}

// the experiment folder: a new one for EXP.toml, or --resume's
core::Result<std::pair<std::string, runs::Experiment>> setup(const ExperimentOptions& o) {
  if (!o.resume.empty()) {
    const std::string dir = folder(o.resume);
    auto e = runs::read_experiment_folder(dir);
    if (!e) return e.diagnostics();
    return std::pair{dir, std::move(e).value()};
  }
  auto e = runs::load_experiment(o.file);
  if (!e) return e.diagnostics();
  const std::string dir = folder(o.out.empty() ? "out/" + e->name : o.out);
  if (auto made = runs::create_experiment_folder(dir, *e); !made) return made.diagnostics();
  return std::pair{dir, std::move(e).value()};
}

}  // namespace

int run_experiment(const ExperimentOptions& options, std::ostream& out, std::ostream& err) {
  auto opened = EvaluationFarm::open(options.mpi, options.workers, options.evaluator, err);
  if (!opened) return fail(err, opened.diagnostics());
  EvaluationFarm& farm = **opened;
  if (farm.serves()) return farm.serve(err);
  auto made = setup(options);
  if (!made) {
    farm.abandon();
    return fail(err, made.diagnostics());
  }
  const std::string dir = made->first;
  ExperimentRunner runner(dir, std::move(made->second), options, err);
  if (const int code = runner.run(farm); code != kExitOk) return code;
  farm.done();  // the other ranks are not needed for the reports

  // each run's report (the summary's gallery links to them), then the summary
  if (!options.no_report)
    for (const auto& job : runner.jobs()) {
      std::error_code ec;
      if (fs::exists(job.dir + "/" + runs::kReportDir + "/index.html", ec)) continue;
      if (const int code = run_report({job.dir}, out, err); code != kExitOk) return code;
    }
  if (const int code = run_summary({{dir}, dir + "/" + runs::kSummaryDir}, out, err); code != kExitOk) return code;
  out << "experiment folder: " << dir << "\n";
  return kExitOk;
}

}  // namespace adam::app
