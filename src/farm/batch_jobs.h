#pragma once
// A batch of robots as the jobs that go to worker processes or MPI ranks, and their
// results folded back into one evaluation per robot: one job per robot for their own
// evaluations, one per part of each robot for the reference ones (evo::EvaluationParts),
// so that a verification round of a few robots still spreads over every worker.

#include <functional>
#include <string>
#include <vector>

#include "evo/evaluator.h"
#include "robot/robot.h"

namespace adam::farm {

class BatchJobs {
 public:
  /// One job per robot: its own evaluation.
  static BatchJobs own(const std::vector<robot::Robot>& robots);
  /// One job per part of each robot, robot after robot; a robot whose parts cannot be
  /// counted (`count` throws) has no job and fails with the reason, as one of none does.
  static BatchJobs reference(const std::vector<robot::Robot>& robots,
                             const std::function<int(const robot::Robot&)>& count);

  /// The encoded jobs (job_codec.h); a job's index is its place here.
  const std::vector<std::string>& jobs() const { return m_jobs; }
  /// One evaluation per robot from one per job, in the order of jobs():
  /// evo::least_of_parts of each robot's parts.
  std::vector<evo::Evaluation> fold(const std::vector<evo::Evaluation>& results) const;

 private:
  std::vector<std::string> m_jobs;
  std::vector<std::size_t> m_first;    ///< robot i's jobs are [m_first[i], m_first[i + 1])
  std::vector<std::string> m_failure;  ///< why robot i has no job, or empty
};

struct Job;

/// A worker's side of one job: the robot's own evaluation by `fn`, or its part by
/// `reference`, guarded as by evo::evaluate_guarded.
evo::Evaluation evaluate_job(const Job& job, const evo::EvaluateOne& fn, const evo::EvaluationParts& reference);

}  // namespace adam::farm
