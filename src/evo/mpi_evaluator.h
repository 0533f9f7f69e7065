#pragma once
// Evaluation spread over MPI ranks: rank 0 runs the evolution and hands robots out one at
// a time to ranks 1..N-1, which evaluate them and send the results back; with a single
// rank, rank 0 evaluates in its own process. Results are stored by the robot's index and
// cross as bit patterns, so any number of ranks gives the same run as one process.
//
// A rank that dies ends the MPI job (MPI's default error handling); the run's last
// checkpoint, written atomically after every iteration, is then intact and the run can be
// resumed, with or without MPI.
//
// NOTE: MPI must be initialised (mpi_session) before these are made, from one thread.

#include <memory>
#include <string>

#include "evo/evaluator.h"

namespace adam::evo {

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

/// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun).
bool launched_by_mpi();

/// Rank 0's side. With one rank it evaluates in process.
class MpiEvaluator final : public Evaluator {
 public:
  MpiEvaluator(EvaluateOne fn, int size);
  ~MpiEvaluator() override;  ///< tells the worker ranks to stop
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;
  std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) override;
  int workers() const { return m_size > 1 ? m_size - 1 : 1; }

 private:
  EvaluateOne m_fn;
  int m_size;
};

/// A worker rank's side: evaluates robots from rank 0 until told to stop.
void serve_mpi_rank(const EvaluateOne& fn);

/// Rank 0's `text` on every rank (others pass anything), e.g. the settings of a run.
std::string broadcast_from_root(const std::string& text);

}  // namespace adam::evo
