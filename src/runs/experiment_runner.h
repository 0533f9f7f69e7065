#pragma once
// Every (variant, seed) of an experiment as an ordinary run folder under the experiment's
// folder; `adam experiment` drives it.
//
// The runs go in seed-major order (seed 1 of every variant, then seed 2, ...), so that an
// experiment stopped early has as many seeds of each variant. Several runs go side by side,
// enough that their batches together give every worker at least two robots; each round
// evaluates the next batch of every run going as one batch, so no worker waits for the
// last robot of a small batch. Each run is still an ordinary deterministic run: its files
// do not depend on which runs went beside it, nor on the number of workers or ranks.
// Variants whose simulation settings (or worker time limit) differ cannot share worker
// processes, which know one set of settings: they run one group after the other.
//
//   ExperimentRunner runner(dir, experiment);
//   for (const auto& group : runner.groups())
//     ... make an evaluator for group.front()->variant->config ...
//     runner.run_group(group, evaluator, workers, listener);

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "evo/evaluator.h"
#include "runs/experiment.h"
#include "runs/run_record.h"

namespace adam::runs {

/// One (variant, seed) of an experiment.
struct ExperimentJob {
  const Variant* variant = nullptr;
  std::uint64_t seed = 0;
  std::string dir;    ///< its run folder
  std::string label;  ///< "mutation-only/seed-3"
};

/// Where a runner's news go: lines to keep, and the counts of a progress line.
class ExperimentListener {
 public:
  struct Counts {
    int complete = 0;                       ///< runs finished
    int runs = 0;                           ///< runs of the experiment
    int going = 0;                          ///< runs side by side now
    std::int64_t evaluations = 0;           ///< made, by every session of every run
    std::int64_t planned = 0;               ///< evaluations of the whole experiment
    double evaluations_per_second = 0.0;    ///< of this process
  };
  virtual ~ExperimentListener() = default;
  virtual void say(const std::string& line) = 0;
  virtual void show(const Counts& counts) = 0;
};

class ExperimentRunner {
 public:
  ExperimentRunner(std::string dir, Experiment experiment);

  const std::string& dir() const { return m_dir; }
  const Experiment& experiment() const { return m_experiment; }
  const std::vector<ExperimentJob>& jobs() const { return m_jobs; }

  /// The jobs by the settings their worker processes need, in the order of first use.
  std::vector<std::vector<const ExperimentJob*>> groups() const;

  enum class End { done, interrupted };

  /// The runs of one group, side by side on `evaluator` (`workers` evaluators), each
  /// resumed where it stopped or started; a run already complete is counted and left as
  /// it is. Stops after a round when core::interrupted() says so, every checkpoint saved.
  /// A run folder whose config is not its variant's is an error naming the key.
  core::Result<End> run_group(const std::vector<const ExperimentJob*>& group, evo::Evaluator& evaluator, int workers,
                              ExperimentListener& listener);

 private:
  struct Going;
  core::Result<bool> open(const ExperimentJob& job, evo::Evaluator& evaluator, std::vector<Going>& going,
                          ExperimentListener& listener);
  /// Verifies the run's hall of fame and writes its last files; false if interrupted first.
  core::Result<bool> finish(Going& g, ExperimentListener& listener);
  core::Result<bool> fill(const std::vector<const ExperimentJob*>& group, std::size_t& next, std::vector<Going>& going,
                          evo::Evaluator& evaluator, int workers, ExperimentListener& listener);
  void show(const std::vector<Going>& going, ExperimentListener& listener) const;

  std::string m_dir;
  Experiment m_experiment;
  std::vector<ExperimentJob> m_jobs;
  std::chrono::steady_clock::time_point m_start;
  std::vector<BaselineResult> m_baselines;  ///< of the current group's settings
  std::int64_t m_planned = 0;               ///< evaluations of the whole experiment
  std::int64_t m_done_evaluations = 0;      ///< of the complete runs
  std::int64_t m_session_evaluations = 0;   ///< made by this process
  int m_complete = 0;
};

}  // namespace adam::runs
