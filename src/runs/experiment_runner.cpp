#include "runs/experiment_runner.h"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/interrupt.h"
#include "core/numbers.h"
#include "runs/experiment_folder.h"
#include "runs/run_files.h"
#include "runs/run_session.h"

namespace adam::runs {

namespace fs = std::filesystem;

namespace {

// A run's step, answered from batches evaluated beforehand in the order the step asks for
// them. The first batch it has no answer for it keeps and throws Pending: evo's runs
// change nothing when their evaluator throws (evolution.h), so the step can be tried
// again once that batch is evaluated, until it goes through (a step asks for its
// children, then, with verify_top, for the reference episodes of some of them).
class Replay final : public evo::Evaluator {
 public:
  struct Pending {};
  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override { return answer(robots, false); }
  std::vector<evo::Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override {
    return answer(robots, true);
  }
  /// The batch the last try stopped at, and whether it asked for the reference episodes.
  const std::vector<robot::Robot>& pending() const { return m_pending; }
  bool pending_reference() const { return m_pending_reference; }
  /// Its results; the next try gets past it.
  void answer_pending(std::vector<evo::Evaluation> results) {
    m_answers.push_back({std::move(m_pending), m_pending_reference, std::move(results)});
    m_pending.clear();
  }
  void rewind() { m_next = 0; }

 private:
  struct Answered {
    std::vector<robot::Robot> robots;
    bool reference = false;
    std::vector<evo::Evaluation> results;
  };
  std::vector<evo::Evaluation> answer(const std::vector<robot::Robot>& robots, bool reference) {
    if (m_next < m_answers.size()) {
      const Answered& a = m_answers[m_next++];
      if (a.reference != reference || a.robots != robots)
        throw std::logic_error("a run asked for another batch than its earlier try did");
      return a.results;
    }
    m_pending = robots;
    m_pending_reference = reference;
    throw Pending{};
  }
  std::vector<Answered> m_answers;
  std::size_t m_next = 0;
  std::vector<robot::Robot> m_pending;
  bool m_pending_reference = false;
};

std::string baseline_text(const std::vector<BaselineResult>& baselines) {
  std::string text;
  for (const auto& b : baselines) text += (text.empty() ? "" : ", ") + b.name + " " + core::format_fixed(b.fitness, 3) + " m";
  return text;
}

// the settings that worker processes are made for: variants that agree on them share them
std::string pool_key(const RunConfig& c) {
  std::string key = core::format_double(c.evolution.worker_time_limit);
  for (const auto& v : config_values(c))
    if (v.key.rfind("simulation.", 0) == 0) key += " " + core::format_double(v.value);
  return key;
}

// "evolution.population is 30": the first key in which `found` is not `wanted` (the
// worker count changes no result); empty when there is none
std::string differing(const RunConfig& found, const RunConfig& wanted) {
  if (found.seed != wanted.seed) return "seed is " + std::to_string(found.seed);
  const auto a = config_values(found);
  const auto b = config_values(wanted);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].value != b[i].value && a[i].key != "evolution.workers")
      return a[i].key + " is " + toml_number(a[i].value, a[i].integer);
  return "";
}

}  // namespace

struct ExperimentRunner::Going {
  const ExperimentJob* job;
  RunSession session;
};

ExperimentRunner::ExperimentRunner(std::string dir, Experiment experiment)
    : m_dir(std::move(dir)), m_experiment(std::move(experiment)), m_start(std::chrono::steady_clock::now()) {
  for (const std::uint64_t seed : m_experiment.seeds)
    for (const auto& v : m_experiment.variants)
      m_jobs.push_back({&v, seed, experiment_run_dir(m_dir, v, seed), v.folder + "/seed-" + std::to_string(seed)});
  for (const auto& j : m_jobs)
    m_planned += static_cast<std::int64_t>(j.variant->config.evolution.population) *
                 (j.variant->config.evolution.iterations + 1);
}

std::vector<std::vector<const ExperimentJob*>> ExperimentRunner::groups() const {
  std::vector<std::string> keys;
  std::map<std::string, std::vector<const ExperimentJob*>> by_key;
  for (const auto& j : m_jobs) {
    const std::string key = pool_key(j.variant->config);
    if (!by_key.count(key)) keys.push_back(key);
    by_key[key].push_back(&j);
  }
  std::vector<std::vector<const ExperimentJob*>> out;
  for (const auto& key : keys) out.push_back(by_key[key]);
  return out;
}

// the run's session, new or resumed, joins `going`; a run complete already is only counted
core::Result<bool> ExperimentRunner::open(const ExperimentJob& job, evo::Evaluator& evaluator, std::vector<Going>& going,
                                          ExperimentListener& listener) {
  const RunConfig config = run_config(*job.variant, job.seed);
  std::error_code ec;
  auto session = fs::exists(job.dir + "/" + kConfigFile, ec) ? RunSession::resume(job.dir, job.variant->name)
                                                              : RunSession::start(job.dir, config, job.variant->name);
  if (!session) return session.diagnostics();
  if (auto differs = differing(session->config(), config); !differs.empty())
    return core::error_at(job.dir + "/" + kConfigFile, 0, 0,
                          differs + ", but variant '" + job.variant->name + "' of " + m_dir + "/" + kExperimentFile +
                              " gives this run another: it is not this experiment's run");
  if (session->complete()) {
    m_done_evaluations += session->evolution().state().evaluations;
    ++m_complete;
    return true;
  }
  if (session->needs_baselines()) {
    if (m_baselines.empty()) {
      auto measured = measure_baselines(config, evaluator);
      if (!measured) return measured.diagnostics();
      m_baselines = std::move(measured).value();
      listener.say("baselines: " + baseline_text(m_baselines));
    }
    session->set_baselines(m_baselines);
  }
  going.push_back({&job, std::move(session).value()});
  return true;
}

core::Result<bool> ExperimentRunner::finish(Going& g, ExperimentListener& listener) {
  // the hall of fame verified as `adam evolve` does, so that the summary shows whose
  // distances belong to the robots; interrupted, the run stays ended but for its last
  // files, and a resumed experiment verifies it again
  const auto robust = g.session.verify_hall_of_fame();
  if (!robust) return false;
  if (auto f = g.session.finish(); !f) return f;
  ++m_complete;
  m_done_evaluations += g.session.evolution().state().evaluations;
  listener.say("done " + g.job->label + ": best " + core::format_fixed(g.session.evolution().best().fitness, 3) +
               " m, hall of fame " + std::to_string(*robust) + "/" +
               std::to_string(g.session.record().hall_of_fame.size()) + " robust (" +
               std::to_string(m_complete) + " of " + std::to_string(m_jobs.size()) + " runs)");
  return true;
}

// more runs of the group going until their batches give every worker two robots
core::Result<bool> ExperimentRunner::fill(const std::vector<const ExperimentJob*>& group, std::size_t& next,
                                          std::vector<Going>& going, evo::Evaluator& evaluator, int workers,
                                          ExperimentListener& listener) {
  int robots = 0;
  for (const auto& g : going) robots += g.session.config().evolution.population;
  while (next < group.size() && (going.empty() || robots < 2 * workers)) {
    const std::size_t before = going.size();
    if (auto opened = open(*group[next++], evaluator, going, listener); !opened) return opened;
    if (going.size() == before) continue;
    going.back().session.set_workers(workers);
    if (going.back().session.evolution().finished()) {  // ended but for its last files
      auto f = finish(going.back(), listener);
      if (!f || !*f) return f;  // an error, or interrupted
      going.pop_back();
      continue;
    }
    robots += going.back().session.config().evolution.population;
  }
  return true;
}

core::Result<ExperimentRunner::End> ExperimentRunner::run_group(const std::vector<const ExperimentJob*>& group,
                                                                evo::Evaluator& evaluator, int workers,
                                                                ExperimentListener& listener) {
  m_baselines.clear();
  std::size_t next = 0;
  std::vector<Going> going;
  if (auto f = fill(group, next, going, evaluator, workers, listener); !f) return f.diagnostics();
  if (core::interrupted()) return End::interrupted;
  while (!going.empty()) {
    // 1. one round: every run's next step. Each try of a step stops at a batch not yet
    //    evaluated; the batches of all the runs, of one kind, are evaluated as one
    std::vector<Replay> replays(going.size());
    std::vector<std::size_t> trying(going.size());
    for (std::size_t k = 0; k < going.size(); ++k) trying[k] = k;
    while (!trying.empty()) {
      std::vector<std::size_t> asking;
      for (const std::size_t k : trying) {
        replays[k].rewind();
        try {
          if (auto saved = going[k].session.step(replays[k]); !saved) return saved.diagnostics();
        } catch (const Replay::Pending&) {
          asking.push_back(k);
        }
      }
      for (const bool reference : {false, true}) {
        std::vector<robot::Robot> all;
        for (const std::size_t k : asking)
          if (replays[k].pending_reference() == reference)
            all.insert(all.end(), replays[k].pending().begin(), replays[k].pending().end());
        if (all.empty()) continue;
        const std::vector<evo::Evaluation> results = reference ? evaluator.evaluate_reference(all) : evaluator.evaluate(all);
        if (!reference) m_session_evaluations += static_cast<std::int64_t>(all.size());
        auto from = results.begin();
        for (const std::size_t k : asking) {
          if (replays[k].pending_reference() != reference) continue;
          const auto to = from + static_cast<std::ptrdiff_t>(replays[k].pending().size());
          replays[k].answer_pending({from, to});
          from = to;
        }
      }
      trying = std::move(asking);
    }
    // 2. the runs that ended make room for the next ones
    for (auto g = going.begin(); g != going.end();) {
      if (!g->session.evolution().finished()) {
        ++g;
        continue;
      }
      auto f = finish(*g, listener);
      if (!f) return f.diagnostics();
      if (!*f) break;  // interrupted while verifying: the check below ends the group
      g = going.erase(g);
    }
    if (core::interrupted()) {
      show(going, listener);
      return End::interrupted;
    }
    if (auto f = fill(group, next, going, evaluator, workers, listener); !f) return f.diagnostics();
    show(going, listener);
    if (core::interrupted()) return End::interrupted;
  }
  return End::done;
}

void ExperimentRunner::show(const std::vector<Going>& going, ExperimentListener& listener) const {
  ExperimentListener::Counts c;
  c.complete = m_complete;
  c.runs = static_cast<int>(m_jobs.size());
  c.going = static_cast<int>(going.size());
  c.evaluations = m_done_evaluations;
  for (const auto& g : going) c.evaluations += g.session.evolution().state().evaluations;
  c.planned = m_planned;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  c.evaluations_per_second = seconds > 0 ? static_cast<double>(m_session_evaluations) / seconds : 0.0;
  listener.show(c);
}

}  // namespace adam::runs
