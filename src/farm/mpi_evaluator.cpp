#include "farm/mpi_evaluator.h"

#include <mpi.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "farm/batch_jobs.h"
#include "farm/job_codec.h"

namespace adam::farm {

namespace {

constexpr int kJobTag = 1;
constexpr int kResultTag = 2;
constexpr int kStopTag = 3;
constexpr int kTimeoutExit = 3;  // the exit code of a rank whose evaluation ran out of time

void send(const std::string& bytes, int to, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// the next message from `from` (or any rank), whole. It waits by polling with short
// sleeps rather than in MPI_Probe, which spins: rank 0 mostly waits, and on a machine
// with as many ranks as cores a spinning rank 0 would take a core from an evaluator.
std::string receive(int from, int& source, int& tag) {
  MPI_Status status;
  for (int ready = 0;;) {
    MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
    if (ready) break;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = status.MPI_SOURCE;
  tag = status.MPI_TAG;
  return bytes;
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

MpiEvaluator::MpiEvaluator(int size, std::function<int(const robot::Robot&)> reference_parts)
    : m_size(size), m_reference_parts(std::move(reference_parts)) {
  if (size < 2) throw std::invalid_argument("MpiEvaluator needs at least 2 ranks");
}

MpiEvaluator::~MpiEvaluator() {
  for (int r = 1; r < m_size; ++r) send("", r, kStopTag);
}

std::vector<evo::Evaluation> MpiEvaluator::evaluate(const std::vector<robot::Robot>& robots) {
  const BatchJobs batch = BatchJobs::own(robots);
  return batch.fold(run(batch.jobs()));
}

std::vector<evo::Evaluation> MpiEvaluator::evaluate_reference(const std::vector<robot::Robot>& robots) {
  if (!m_reference_parts) return Evaluator::evaluate_reference(robots);
  const BatchJobs batch = BatchJobs::reference(robots, m_reference_parts);
  return batch.fold(run(batch.jobs()));
}

std::vector<evo::Evaluation> MpiEvaluator::run(const std::vector<std::string>& jobs) {
  std::vector<evo::Evaluation> out(jobs.size());
  // one job at a time to each idle rank, the next as soon as it answers
  std::size_t next = 0, pending = 0;
  const auto hand_out = [&](int rank) {
    send(jobs[next], rank, kJobTag);
    ++next;
    ++pending;
  };
  for (int r = 1; r < m_size && next < jobs.size(); ++r) hand_out(r);
  while (pending > 0) {
    int source = 0, tag = 0;
    auto reply = decode_result(receive(MPI_ANY_SOURCE, source, tag));
    if (tag != kResultTag || !reply || reply->index >= out.size())
      throw std::runtime_error("malformed result from MPI rank " + std::to_string(source));
    out[reply->index] = std::move(reply->evaluation);
    --pending;
    if (next < jobs.size()) hand_out(source);
  }
  return out;
}

namespace {
// the watchdog of serve_mpi_rank; only async-signal-safe calls
void on_evaluation_timeout(int) {
  static const char kMessage[] =
      "adam: an MPI rank took longer than worker_time_limit to evaluate a robot; the run stops with its "
      "checkpoint intact (resume it without MPI, where worker processes score such a robot 0)\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(kTimeoutExit);
}

void arm_watchdog(double seconds) {
  itimerval t{};
  const auto whole = static_cast<long>(seconds);
  t.it_value.tv_sec = whole;
  t.it_value.tv_usec = static_cast<long>((seconds - static_cast<double>(whole)) * 1e6);
  ::setitimer(ITIMER_REAL, &t, nullptr);
}
}  // namespace

void serve_mpi_rank(const evo::EvaluateOne& fn, const evo::EvaluationParts& reference, double time_limit) {
  std::signal(SIGALRM, on_evaluation_timeout);
  for (;;) {
    int source = 0, tag = 0;
    const std::string bytes = receive(0, source, tag);
    if (tag == kStopTag) return;
    const auto job = decode_job(bytes);
    if (!job) throw std::runtime_error("malformed job from MPI rank 0");
    arm_watchdog(time_limit);
    const evo::Evaluation e = evaluate_job(*job, fn, reference);
    arm_watchdog(0.0);
    send(encode_result(job->index, e), 0, kResultTag);
  }
}

std::string broadcast_from_root(const std::string& text) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  unsigned long long size = rank == 0 ? text.size() : 0;
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::string out = rank == 0 ? text : std::string(static_cast<std::size_t>(size), '\0');
  MPI_Bcast(out.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD);
  return out;
}

}  // namespace adam::farm
