#pragma once
// Jobs in worker processes. ODE's QuickStep shuffles with one process-global seed, so two
// simulations in threads of one process would make their results depend on scheduling;
// separate processes cannot disturb each other. The evolution's ProcessPool
// (process_pool.h) and the report's dossiers run on it.
//
// Each worker is a fork() of the caller, joined to it by a socket pair (a two-way pipe)
// that carries jobs one way and replies back, as bytes, each framed by its length. One job
// at a time goes to each idle worker; replies are stored by the job's index. A worker that
// dies (a crash, an exit) or takes longer than the time limit (it is then killed) is
// replaced, and its job fails with the reason, e.g. "worker crashed (signal 11)" or
// "worker timed out after 30 s".
//
// NOTE: determinism. A reply depends only on the job and the serving function, never on
// which worker ran it or when. Only a time-out depends on the machine.
//
// Robustness: every child is waited for (no zombies), system calls are retried on EINTR,
// writes use MSG_NOSIGNAL (no SIGPIPE in the caller), workers die with the process that
// made them (PR_SET_PDEATHSIG) and exit when their pipe closes, and they ignore SIGINT and
// SIGTERM so that a Ctrl-C on the terminal, or a stop sent to the whole process group (as
// a batch system sends it), reaches only the caller, which decides what to do.
//
// NOTE: thread-safety. Create and destroy a pool from one thread of a process that runs
// no other threads at that moment: fork() copies only the calling thread, and the
// workers are tied to the life of the thread that forked them. run() forks too, to
// replace a lost worker, unless PoolOptions::replace_lost is false.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <functional>
#include <string_view>

namespace adam::farm {

struct PoolOptions {
  int workers = 1;           ///< processes, in [1, 256]
  double time_limit = 30.0;  ///< s allowed for one job, > 0
  /// Whether a lost worker is replaced by a new fork. Without it, the jobs go on in the
  /// workers left, and fail with "no worker left" once none is; run() then never forks, so
  /// it may be called from a thread while others run (the report's dossiers do).
  bool replace_lost = true;
};

/// What a worker does with a job: its reply. It runs in the worker's process, so what it
/// changes there (globals, the environment) stays there; an exception it lets out ends the
/// worker (exit status 4), and the job fails with "worker crashed (exit status 4)".
using Serve = std::function<std::string(std::string_view job)>;

/// A job's outcome: its reply, or why the worker gave none.
struct Reply {
  std::string bytes;
  std::string failure;  ///< empty when `bytes` is the reply
};

class WorkerPool {
 public:
  /// Starts the workers; throws std::invalid_argument for options out of range and
  /// std::system_error when a process cannot be started.
  WorkerPool(Serve serve, PoolOptions options);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// One reply per job, in the same order. When `stop` is given and returns true (it is
  /// asked at least every 100 ms), the busy workers are killed and the jobs not done fail
  /// with "interrupted".
  std::vector<Reply> run(const std::vector<std::string>& jobs, const std::function<bool()>& stop = {});

  int workers() const { return static_cast<int>(m_workers.size()); }
  /// Workers lost to crashes, time-outs and interrupts so far (each is replaced when next
  /// needed).
  int lost_workers() const { return m_lost; }
  /// Process ids of the running workers, in slot order.
  std::vector<int> worker_pids() const;

 private:
  struct Worker {
    int pid = -1;          ///< -1 when the slot has no process
    int fd = -1;           ///< the caller's end of the socket pair
    std::string inbox;     ///< bytes of a reply received so far
    long job = -1;         ///< index of the job being done, -1 when idle
    std::chrono::steady_clock::time_point deadline;
  };

  /// One call of run: its jobs, their replies and how far it has got.
  struct Batch {
    const std::vector<std::string>& jobs;
    std::vector<Reply> replies;  ///< one per job, by index
    std::size_t next = 0;        ///< the first job not yet handed out
    std::size_t finished = 0;    ///< replies in so far
  };

  void start(Worker& worker);
  /// Ends the worker's process (killing it first if `kill`) and returns why it ended.
  std::string stop(Worker& worker, bool kill);
  void abandon_jobs();

  // the steps of run, in order
  /// One job to each idle worker.
  void send_jobs(Batch& batch);
  /// Waits for a reply, an end, the first deadline or `most`; the busy workers with
  /// something to read.
  std::vector<Worker*> wait_for_replies(std::chrono::steady_clock::duration most);
  /// Reads what the worker sent; its result is stored once the whole reply is in.
  void read_reply(Batch& batch, Worker& worker);
  /// Kills the workers that ran out of time.
  void kill_late(Batch& batch);
  /// Starts a worker in the slot if it is empty and gives it job `index`; false when the
  /// worker is gone.
  bool hand_over(Worker& worker, std::size_t index, const std::string& job);
  /// Stops the worker and fails its job with `reason`, or with how the process ended if
  /// `reason` is empty.
  void lose(Batch& batch, Worker& worker, bool kill, std::string reason);
  /// Kills the busy workers; every job not done fails with "interrupted".
  void interrupt(Batch& batch);

  Serve m_serve;
  PoolOptions m_options;
  std::vector<Worker> m_workers;
  int m_lost = 0;
};

}  // namespace adam::farm
