#pragma once
// Evaluation in worker processes. ODE's QuickStep shuffles with one process-global seed,
// so two simulations in threads of one process would make fitness depend on scheduling;
// separate processes cannot disturb each other.
//
// Each worker is a fork() of the caller, joined to it by a socket pair (a two-way pipe)
// that carries jobs one way and results back (job_codec.h), each framed by its length.
// One robot at a time goes to each idle worker; results are stored by the robot's index.
// A worker that dies (a crash, an exit) or takes longer than the time limit (it is then
// killed) is replaced, and its robot scores 0 with the reason, e.g.
// "worker crashed (signal 11)" or "worker timed out after 30 s".
//
// NOTE: determinism. A robot's result depends only on the robot and the evaluation
// function, never on which worker ran it or when, so any number of workers gives
// bit-identical results (fitness crosses the pipe as its bit pattern). Only a time-out
// depends on the machine.
//
// Robustness: every child is waited for (no zombies), system calls are retried on EINTR,
// writes use MSG_NOSIGNAL (no SIGPIPE in the caller), workers die with the process that
// made them (PR_SET_PDEATHSIG) and exit when their pipe closes, and they ignore SIGINT so
// that a Ctrl-C on the terminal reaches only the caller, which decides what to do.
//
// NOTE: thread-safety. Create, use and destroy a pool from one thread of a process that
// runs no other threads at that moment: fork() copies only the calling thread, and the
// workers are tied to the life of the thread that forked them.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "evo/config.h"
#include "evo/evaluator.h"

namespace adam::farm {

struct PoolOptions {
  int workers = 1;           ///< processes, in [1, 256]
  double time_limit = 30.0;  ///< s allowed for one evaluation, > 0
};

/// The config's workers (0 = core::processor_count()) and time limit.
PoolOptions pool_options(const evo::Config& config);

class ProcessPool final : public evo::Evaluator {
 public:
  /// Starts the workers; throws std::invalid_argument for options out of range and
  /// std::system_error when a process cannot be started.
  ProcessPool(evo::EvaluateOne fn, PoolOptions options);
  ~ProcessPool() override;
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  std::vector<evo::Evaluation> evaluate(const std::vector<robot::Robot>& robots) override;

  int workers() const { return static_cast<int>(m_workers.size()); }
  /// Workers lost to crashes and time-outs so far (each is replaced when next needed).
  int lost_workers() const { return m_lost; }
  /// Process ids of the running workers, in slot order.
  std::vector<int> worker_pids() const;

 private:
  struct Worker {
    int pid = -1;          ///< -1 when the slot has no process
    int fd = -1;           ///< the caller's end of the socket pair
    std::string inbox;     ///< bytes of a reply received so far
    long job = -1;         ///< index of the robot being evaluated, -1 when idle
    std::chrono::steady_clock::time_point deadline;
  };

  /// One call of evaluate: its robots, their results and how far it has got.
  struct Batch {
    const std::vector<robot::Robot>& robots;
    std::vector<evo::Evaluation> results;  ///< one per robot, by index
    std::size_t next = 0;                  ///< the first robot not yet handed out
    std::size_t finished = 0;              ///< results in so far
  };

  void start(Worker& worker);
  /// Ends the worker's process (killing it first if `kill`) and returns why it ended.
  std::string stop(Worker& worker, bool kill);
  void abandon_jobs();

  // the steps of evaluate, in order
  /// One robot to each idle worker.
  void send_jobs(Batch& batch);
  /// Waits for a reply, an end or the first deadline; the busy workers with something to read.
  std::vector<Worker*> wait_for_replies();
  /// Reads what the worker sent; its result is stored once the whole reply is in.
  void read_reply(Batch& batch, Worker& worker);
  /// Kills the workers that ran out of time.
  void kill_late(Batch& batch);
  /// Starts a worker in the slot if it is empty and gives it robot `index`, encoded as
  /// `job`; false when the worker is gone.
  bool hand_over(Worker& worker, std::size_t index, const std::string& job);
  /// Stops the worker and scores its robot 0 with `reason`, or with how the process
  /// ended if `reason` is empty.
  void lose(Batch& batch, Worker& worker, bool kill, std::string reason);

  evo::EvaluateOne m_fn;
  PoolOptions m_options;
  std::vector<Worker> m_workers;
  int m_lost = 0;
};

}  // namespace adam::farm
