#include "farm/worker_pool.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/bytes.h"
#include "core/numbers.h"

namespace adam::farm {

namespace {

using Clock = std::chrono::steady_clock;

// a frame is a u32 length and that many bytes; longer ones are malformed
constexpr std::uint32_t kMaxFrame = 64u << 20;
// how often a run that can be stopped asks whether to stop
constexpr std::chrono::milliseconds kStopCheck{100};

std::system_error system_failure(const char* what) { return {errno, std::generic_category(), what}; }

bool send_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool send_frame(int fd, std::string_view payload) {
  core::ByteWriter out;
  out.u32(static_cast<std::uint32_t>(payload.size()));
  out.raw(payload);
  return send_all(fd, out.bytes());
}

bool read_exact(int fd, char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::read(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// the worker's side: serve jobs until the pipe closes or the caller is gone
[[noreturn]] void serve(int fd, const Serve& fn) {
  for (;;) {
    char header[4];
    if (!read_exact(fd, header, sizeof header)) ::_exit(0);
    core::ByteReader length(std::string_view(header, sizeof header));
    const std::uint32_t size = length.u32();
    if (size > kMaxFrame) ::_exit(3);
    std::string frame(size, '\0');
    if (!read_exact(fd, frame.data(), size)) ::_exit(0);
    std::string reply;
    try {
      reply = fn(frame);
    } catch (...) {
      ::_exit(4);  // never unwind into the caller's code, which this copy of it must not run
    }
    if (!send_frame(fd, reply)) ::_exit(0);
  }
}

std::string describe_end(int status) {
  if (WIFSIGNALED(status)) return "worker crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "worker crashed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  return "worker crashed";
}

// waits for `pid`; one that has not ended within `grace` is killed. -1 when the status is
// unknown (someone else reaped it).
int reap(pid_t pid, std::chrono::milliseconds grace) {
  const auto give_up = Clock::now() + grace;
  bool killed = false;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, killed ? 0 : WNOHANG);
    if (r == pid) return status;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return -1;
    if (!killed && Clock::now() >= give_up) {
      ::kill(pid, SIGKILL);
      killed = true;
      continue;
    }
    ::usleep(1000);
  }
}

int poll_timeout_ms(Clock::time_point now, Clock::time_point deadline) {
  if (deadline <= now) return 0;
  const double ms = std::ceil(std::chrono::duration<double, std::milli>(deadline - now).count());
  return ms >= INT_MAX ? INT_MAX : static_cast<int>(ms);
}

}  // namespace

WorkerPool::WorkerPool(Serve serve, PoolOptions options) : m_serve(std::move(serve)), m_options(options) {
  if (options.workers < 1 || options.workers > 256)
    throw std::invalid_argument("worker count " + std::to_string(options.workers) + " outside [1, 256]");
  if (!(options.time_limit > 0) || !std::isfinite(options.time_limit))
    throw std::invalid_argument("worker time limit " + core::format_double(options.time_limit) + " s is not > 0");
  m_workers.resize(static_cast<std::size_t>(options.workers));
  try {
    for (auto& w : m_workers) start(w);
  } catch (...) {
    for (auto& w : m_workers)
      if (w.pid > 0) stop(w, true);
    throw;
  }
}

WorkerPool::~WorkerPool() {
  // idle workers exit when their pipe closes; busy ones (a run that threw) are killed
  for (auto& w : m_workers) {
    if (w.fd >= 0) ::close(w.fd);
    w.fd = -1;
    if (w.pid > 0 && w.job >= 0) ::kill(w.pid, SIGKILL);
  }
  for (auto& w : m_workers)
    if (w.pid > 0) reap(w.pid, std::chrono::seconds(2));
}

std::vector<int> WorkerPool::worker_pids() const {
  std::vector<int> out;
  for (const auto& w : m_workers)
    if (w.pid > 0) out.push_back(w.pid);
  return out;
}

void WorkerPool::start(Worker& worker) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) throw system_failure("socketpair");
  const pid_t master = ::getpid();
  // buffered output would otherwise be written twice if a worker flushes it
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const auto error = system_failure("fork");
    ::close(fds[0]);
    ::close(fds[1]);
    throw error;
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != master) ::_exit(0);  // the caller died before prctl took effect
    // a Ctrl-C, or a SIGTERM to the whole process group (a batch system's stop), is the
    // caller's to handle: it finishes the iteration with its workers, then saves
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    // a worker holds no copy of the caller's files: other workers' pipes must close when
    // the caller closes them, and a run folder's lock must end with the caller
    const auto own = static_cast<unsigned>(fds[1]);
    if (own > 3) ::close_range(3, own - 1, 0);
    ::close_range(own + 1, ~0U, 0);
    serve(fds[1], m_serve);
  }
  ::close(fds[1]);
  worker.pid = pid;
  worker.fd = fds[0];
  worker.inbox.clear();
  worker.job = -1;
}

std::string WorkerPool::stop(Worker& worker, bool kill) {
  if (worker.fd >= 0) ::close(worker.fd);
  if (kill) ::kill(worker.pid, SIGKILL);
  const int status = reap(worker.pid, std::chrono::seconds(1));
  worker = Worker{};
  return status < 0 ? "worker crashed" : describe_end(status);
}

void WorkerPool::abandon_jobs() {
  for (auto& w : m_workers)
    if (w.pid > 0 && w.job >= 0) stop(w, true);
}

std::vector<Reply> WorkerPool::run(const std::vector<std::string>& jobs, const std::function<bool()>& stop_now) {
  Batch batch{jobs, std::vector<Reply>(jobs.size())};
  try {
    while (batch.finished < jobs.size()) {
      if (stop_now && stop_now()) {
        interrupt(batch);
        break;
      }
      send_jobs(batch);
      for (Worker* w : wait_for_replies(stop_now ? kStopCheck : Clock::duration::max())) read_reply(batch, *w);
      kill_late(batch);
    }
  } catch (...) {
    abandon_jobs();
    throw;
  }
  return std::move(batch.replies);
}

// 1. one job to each idle worker
void WorkerPool::send_jobs(Batch& batch) {
  for (auto& w : m_workers) {
    if (batch.next >= batch.jobs.size()) break;
    if (w.job >= 0 || (w.pid < 0 && !m_options.replace_lost)) continue;
    const std::string& job = batch.jobs[batch.next];
    // a worker that is gone before it got the job (killed while idle) is not the job's
    // fault: the job gets one more try with a fresh worker, or waits for one of those left
    if (!hand_over(w, batch.next, job)) {
      stop(w, false);
      ++m_lost;
      if (!m_options.replace_lost) continue;  // the job waits for a worker left
      if (!hand_over(w, batch.next, job)) lose(batch, w, false, "");
    }
    ++batch.next;
  }
  if (m_options.replace_lost ||
      std::any_of(m_workers.begin(), m_workers.end(), [](const Worker& w) { return w.pid > 0; }))
    return;
  for (; batch.next < batch.jobs.size(); ++batch.next) {
    batch.replies[batch.next].failure = "no worker left (the others were lost)";
    ++batch.finished;
  }
}

bool WorkerPool::hand_over(Worker& worker, std::size_t index, const std::string& job) {
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_options.time_limit));
  if (worker.pid < 0) start(worker);
  worker.job = static_cast<long>(index);
  worker.deadline = Clock::now() + limit;
  return send_frame(worker.fd, job);
}

// 2. wait for a reply, an end, the first deadline or `most`; the busy workers with
// something to read
std::vector<WorkerPool::Worker*> WorkerPool::wait_for_replies(Clock::duration most) {
  std::vector<pollfd> fds;
  std::vector<Worker*> busy;
  Clock::time_point first_deadline = Clock::time_point::max();
  for (auto& w : m_workers)
    if (w.job >= 0) {
      fds.push_back({w.fd, POLLIN, 0});
      busy.push_back(&w);
      first_deadline = std::min(first_deadline, w.deadline);
    }
  if (busy.empty()) return {};
  const auto now = Clock::now();
  const auto until = most < first_deadline - now ? now + most : first_deadline;
  const int ready = ::poll(fds.data(), fds.size(), poll_timeout_ms(now, until));
  if (ready < 0 && errno != EINTR) throw system_failure("poll");
  std::vector<Worker*> readable;
  for (std::size_t k = 0; ready > 0 && k < busy.size(); ++k)
    if (fds[k].revents != 0) readable.push_back(busy[k]);
  return readable;
}

// 3. read what arrived; a reply is complete once its whole frame is in
void WorkerPool::read_reply(Batch& batch, Worker& worker) {
  char buffer[65536];
  const ssize_t got = ::read(worker.fd, buffer, sizeof buffer);
  if (got < 0 && (errno == EINTR || errno == EAGAIN)) return;
  if (got <= 0) {
    lose(batch, worker, false, "");
    return;
  }
  worker.inbox.append(buffer, static_cast<std::size_t>(got));
  if (worker.inbox.size() < 4) return;
  core::ByteReader header(std::string_view(worker.inbox).substr(0, 4));
  const std::uint32_t size = header.u32();
  if (size > kMaxFrame || worker.inbox.size() > 4 + std::size_t{size}) {
    lose(batch, worker, true, "worker sent a malformed reply");
    return;
  }
  if (worker.inbox.size() < 4 + std::size_t{size}) return;
  batch.replies[static_cast<std::size_t>(worker.job)].bytes = worker.inbox.substr(4);
  ++batch.finished;
  worker.job = -1;
  worker.inbox.clear();
}

// 4. kill what ran out of time
void WorkerPool::kill_late(Batch& batch) {
  const auto now = Clock::now();
  for (auto& w : m_workers)
    if (w.job >= 0 && w.deadline <= now)
      lose(batch, w, true, "worker timed out after " + core::format_double(m_options.time_limit) + " s");
}

void WorkerPool::lose(Batch& batch, Worker& worker, bool kill, std::string reason) {
  const auto job = static_cast<std::size_t>(worker.job);
  std::string ended = stop(worker, kill);
  batch.replies[job] = {"", reason.empty() ? std::move(ended) : std::move(reason)};
  ++batch.finished;
  ++m_lost;
}

// the busy workers are killed, and every job without a reply fails
void WorkerPool::interrupt(Batch& batch) {
  for (auto& w : m_workers)
    if (w.job >= 0) lose(batch, w, true, "interrupted");
  for (std::size_t k = batch.next; k < batch.jobs.size(); ++k) batch.replies[k].failure = "interrupted";
  batch.finished = batch.jobs.size();
}

}  // namespace adam::farm
