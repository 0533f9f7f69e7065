#pragma once
// Evaluation spread over MPI ranks: rank 0 runs the evolution and hands robots out one at
// a time to ranks 1..N-1, which evaluate them and send the results back (job_codec.h);
// an MPI job of a single rank uses worker processes instead. Results are stored by the
// robot's index and cross as bit patterns, so any number of ranks gives the same run as
// one process.
//
// A rank that dies ends the MPI job (MPI's default error handling); the run's last
// checkpoint, written atomically after every iteration, is then intact and the run can be
// resumed, with or without MPI.
//
// NOTE: MPI must be initialised (mpi_session) before these are made, from one thread.
// This code lives in libadam_mpi.so (farm/mpi_plugin.h); launched_by_mpi() is in
// farm/mpi_launcher.h.

#include <functional>
#include <memory>
#include <string>

#include "evo/evaluator.h"

namespace adam::farm {

/// MPI_Init on construction, MPI_Finalize on destruction; rank and size of the world.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return m_rank; }
  int size() const { return m_size; }

 private:
  int m_rank = 0;
  int m_size = 1;
};

/// Rank 0's side, handing robots to ranks 1 … size-1 (size ≥ 2: a single rank has
/// nobody to hand them to and uses a ProcessPool instead), and the parts of their
/// reference evaluations, `reference_parts(robot)` of them, one job each.
class MpiEvaluator final : public evo::Evaluator {
 public:
  explicit MpiEvaluator(int size, std::function<int(const robot::Robot&)> reference_parts = {});
  ~MpiEvaluator() override;  ///< tells the worker ranks to stop
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;
  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override;
  std::vector<evo::Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override;
  int workers() const { return m_size - 1; }

 private:
  // one evaluation per job, in their order
  std::vector<evo::Evaluation> run(const std::vector<std::string>& jobs);

  int m_size;
  std::function<int(const robot::Robot&)> m_reference_parts;
};

/// A worker rank's side: evaluates robots from rank 0 (by `fn`, or a part of `reference`
/// when the job asks for one) until told to stop. An evaluation
/// that takes longer than `time_limit` s ends this rank with a message (MPI cannot carry
/// on without it), which stops the job as a dead rank does, its checkpoint intact.
void serve_mpi_rank(const evo::EvaluateOne& fn, const evo::EvaluationParts& reference, double time_limit);

/// Rank 0's `text` on every rank (others pass anything), e.g. the settings of a run.
std::string broadcast_from_root(const std::string& text);

}  // namespace adam::farm
