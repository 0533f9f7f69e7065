#pragma once
// Evaluation in worker processes (worker_pool.h): robots go to the workers as jobs and come
// back as evaluations (job_codec.h). A robot whose worker crashed or ran out of time
// scores 0 with the reason, e.g. "worker crashed (signal 11)" or "worker timed out after
// 30 s".
//
// NOTE: determinism. A robot's result depends only on the robot and the evaluation
// function, never on which worker ran it or when, so any number of workers gives
// bit-identical results (fitness crosses the pipe as its bit pattern).
//
// NOTE: thread-safety, as for WorkerPool: create, use and destroy a pool from one thread
// of a process that runs no other threads at that moment.

#include <functional>
#include <string>
#include <vector>

#include "evo/config.h"
#include "evo/evaluator.h"
#include "farm/worker_pool.h"

namespace adam::farm {

/// The config's workers (0 = core::processor_count()) and time limit.
PoolOptions pool_options(const evo::Config& config);

class ProcessPool final : public evo::Evaluator {
 public:
  /// Starts the workers, which score robots by `fn` and the parts of their reference
  /// evaluations by `reference` (without it those fail); throws as WorkerPool does.
  ProcessPool(evo::EvaluateOne fn, PoolOptions options, evo::EvaluationParts reference = {});

  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override;
  std::vector<evo::Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override;

  int workers() const { return m_pool.workers(); }
  /// Workers lost to crashes and time-outs so far (each is replaced when next needed).
  int lost_workers() const { return m_pool.lost_workers(); }
  /// Process ids of the running workers, in slot order.
  std::vector<int> worker_pids() const { return m_pool.worker_pids(); }

 private:
  // one evaluation per job, in their order
  std::vector<evo::Evaluation> run(const std::vector<std::string>& jobs);

  std::function<int(const robot::Robot&)> m_reference_parts;
  WorkerPool m_pool;
};

}  // namespace adam::farm
