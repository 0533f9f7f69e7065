#include "farm/process_pool.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/machine.h"
#include "evo/evo_test_util.h"
#include "evo/evolution.h"
#include "evo/random_robot.h"
#include "farm/job_codec.h"
#include "support/files.h"

namespace adam::farm {
namespace {

using namespace adam::evo;  // the GA types the pool evaluates

using evo::testing::analytic_fitness;
using evo::testing::small_config;
namespace fs = std::filesystem;

std::vector<robot::Robot> robots(int n, std::uint64_t seed) {
  std::vector<robot::Robot> out;
  core::Rng rng(seed);
  for (int i = 0; i < n; ++i) out.push_back(random_robot(rng, Config{}));
  return out;
}

// a fitness whose bits would show any loss on the way back (-0.0 and a long mantissa)
Evaluation exact_fitness(const robot::Robot& r) {
  if (r.name == "minus zero") return {-0.0, ""};
  return {std::sin(r.modules[0].angle) * 1e-7 + static_cast<double>(r.modules.size()), ""};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// a plain SIGSEGV, even where a sanitizer would catch it and exit otherwise
void crash_now() {
  ::signal(SIGSEGV, SIG_DFL);
  ::raise(SIGSEGV);
}

// the test hooks: a robot named "crash" crashes the process, "hang" never returns
Evaluation hooked(const robot::Robot& r) {
  if (r.name == "crash") crash_now();
  if (r.name == "hang") ::sleep(100);
  if (r.name == "exit") ::_exit(7);
  if (r.name == "throw") throw std::runtime_error("bad robot");
  return exact_fitness(r);
}

bool no_children_left() {
  errno = 0;
  return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

// gone, or a zombie waiting for a reaper that is not this test
bool process_gone(int pid) {
  if (::kill(pid, 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z';
}

TEST(ProcessPool, ResultsAreBitIdenticalForAnyWorkerCount) {
  auto batch = robots(25, 1);
  batch[3].name = "minus zero";
  FunctionEvaluator in_process(exact_fitness);
  const auto expected = in_process.evaluate(batch);
  for (int workers : {1, 2, 3}) {
    ProcessPool pool(exact_fitness, {workers, 10.0});
    EXPECT_EQ(pool.workers(), workers);
    for (int round = 0; round < 2; ++round) {
      const auto got = pool.evaluate(batch);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_TRUE(same_bits(got[i].fitness, expected[i].fitness)) << workers << " workers, robot " << i;
        EXPECT_EQ(got[i].failure, "");
      }
    }
    EXPECT_TRUE(std::signbit(pool.evaluate({batch[3]})[0].fitness));
    EXPECT_TRUE(pool.evaluate({}).empty());
  }
  EXPECT_TRUE(no_children_left());
}

TEST(ProcessPool, ACrashScoresZeroWithTheSignalAndTheRestGoesOn) {
  auto batch = robots(8, 2);
  batch[2].name = "crash";
  batch[5].name = "crash";
  ProcessPool pool(hooked, {2, 10.0});
  const auto before = pool.worker_pids();
  const auto got = pool.evaluate(batch);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (batch[i].name == "crash") {
      EXPECT_EQ(got[i].fitness, 0.0);
      // a sanitizer's SEGV handler would make it an exit status instead
      EXPECT_EQ(got[i].failure.rfind("worker crashed (", 0), 0u) << got[i].failure;
#if !defined(__SANITIZE_ADDRESS__)
      EXPECT_EQ(got[i].failure, "worker crashed (signal 11)");
#endif
    } else {
      EXPECT_EQ(got[i], exact_fitness(batch[i])) << i;
    }
  }
  EXPECT_EQ(pool.lost_workers(), 2);
  // the pool keeps working with fresh workers
  const auto again = pool.evaluate(robots(4, 3));
  for (const auto& e : again) EXPECT_EQ(e.failure, "");
  EXPECT_EQ(pool.workers(), 2);
  EXPECT_NE(pool.worker_pids(), before);
}

TEST(ProcessPool, AHangIsKilledAfterTheTimeLimit) {
  auto batch = robots(5, 4);
  batch[1].name = "hang";
  ProcessPool pool(hooked, {2, 0.2});
  const auto start = std::chrono::steady_clock::now();
  const auto got = pool.evaluate(batch);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(got[1], (Evaluation{0.0, "worker timed out after 0.2 s"}));
  for (std::size_t i : {0u, 2u, 3u, 4u}) EXPECT_EQ(got[i], exact_fitness(batch[i]));
  EXPECT_GE(seconds, 0.2);
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(pool.lost_workers(), 1);
}

TEST(ProcessPool, ExitsAndExceptionsAreFailuresToo) {
  auto batch = robots(3, 5);
  batch[0].name = "exit";
  batch[1].name = "throw";
  ProcessPool pool(hooked, {1, 10.0});
  const auto got = pool.evaluate(batch);
  EXPECT_EQ(got[0], (Evaluation{0.0, "worker crashed (exit status 7)"}));
  EXPECT_EQ(got[1], (Evaluation{0.0, "evaluation failed: bad robot"}));
  EXPECT_EQ(got[2], exact_fitness(batch[2]));
  EXPECT_EQ(pool.lost_workers(), 1);  // an exception does not cost the worker
}

TEST(ProcessPool, NoZombiesAndAPromptShutdown) {
  std::optional<ProcessPool> pool;
  pool.emplace(exact_fitness, PoolOptions{3, 10.0});
  pool->evaluate(robots(6, 6));
  const std::vector<int> pids = pool->worker_pids();
  ASSERT_EQ(pids.size(), 3u);
  const auto start = std::chrono::steady_clock::now();
  pool.reset();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // workers leave when their pipe closes: no kill needed, no grace period waited out
  EXPECT_LT(seconds, 1.0);
  for (int pid : pids) EXPECT_TRUE(process_gone(pid));
  EXPECT_TRUE(no_children_left());
}

// where a busy worker says that it has started its endless evaluation: a file that the worker
// opens itself, since workers close every descriptor they inherit
std::string g_busy_file;

Evaluation busy_forever(const robot::Robot&) {
  const int fd = ::open(g_busy_file.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0600);
  if (fd < 0 || ::write(fd, "b", 1) != 1) ::_exit(9);
  ::close(fd);
  ::sleep(100);
  return {};
}

TEST(ProcessPool, WorkersDieWithTheProcessThatMadeThem) {
  adam::testing::TempDir tmp;
  g_busy_file = tmp / "busy";
  int report[2];
  ASSERT_EQ(::pipe(report), 0);
  const pid_t master = ::fork();
  ASSERT_GE(master, 0);
  if (master == 0) {
    // a master that reports its workers' ids, then waits on two evaluations that never end
    ::close(report[0]);
    ProcessPool pool(busy_forever, {2, 1000.0});
    const auto pids = pool.worker_pids();
    const ssize_t n = ::write(report[1], pids.data(), pids.size() * sizeof(int));
    pool.evaluate(robots(2, 7));
    ::_exit(n > 0 ? 0 : 1);
  }
  ::close(report[1]);
  int pids[2] = {};
  ASSERT_EQ(::read(report[0], pids, sizeof pids), static_cast<ssize_t>(sizeof pids));
  ::close(report[0]);
  const auto started = [] {
    std::error_code ec;
    const auto size = fs::file_size(g_busy_file, ec);
    return !ec && size == 2;
  };
  for (int t = 0; t < 1000 && !started(); ++t)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(started()) << "both workers should have started";
  // both workers sleep inside an evaluation, deaf to their pipe: only the death signal ends them
  ::kill(master, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(master, &status, 0), master);
  for (int pid : pids) {
    bool gone = false;
    for (int t = 0; t < 200 && !gone; ++t) {
      gone = process_gone(pid);
      if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "worker " << pid << " outlived its master";
    if (!gone) ::kill(pid, SIGKILL);
  }
}

TEST(ProcessPool, AWorkerKilledWhileIdleDoesNotCostARobotNorTheCaller) {
  ProcessPool pool(exact_fitness, {1, 10.0});
  const int pid = pool.worker_pids().at(0);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  for (int t = 0; t < 200 && !process_gone(pid); ++t) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // sending to the dead worker fails with EPIPE (not SIGPIPE); the robot goes to a new one
  const auto batch = robots(3, 8);
  const auto got = pool.evaluate(batch);
  for (std::size_t i = 0; i < batch.size(); ++i) EXPECT_EQ(got[i], exact_fitness(batch[i]));
  EXPECT_EQ(pool.lost_workers(), 1);
  EXPECT_NE(pool.worker_pids().at(0), pid);
}

void on_alarm(int) {}

TEST(ProcessPool, SignalsInterruptingTheWaitAreHarmless) {
  struct sigaction action {}, old {};
  action.sa_handler = on_alarm;  // no SA_RESTART: poll and read return EINTR
  ::sigaction(SIGALRM, &action, &old);
  itimerval timer{{0, 1000}, {0, 1000}}, old_timer{};
  ::setitimer(ITIMER_REAL, &timer, &old_timer);
  const auto slow = [](const robot::Robot& r) {
    ::usleep(20000);
    return exact_fitness(r);
  };
  ProcessPool pool(slow, {2, 10.0});
  const auto batch = robots(6, 9);
  const auto got = pool.evaluate(batch);
  ::setitimer(ITIMER_REAL, &old_timer, nullptr);
  ::sigaction(SIGALRM, &old, nullptr);
  for (std::size_t i = 0; i < batch.size(); ++i) EXPECT_EQ(got[i], exact_fitness(batch[i]));
  EXPECT_EQ(pool.lost_workers(), 0);
}

TEST(ProcessPool, OptionsComeFromTheConfigAndAreChecked) {
  Config c;
  c.workers = 0;
  c.worker_time_limit = 7.5;
  EXPECT_EQ(pool_options(c).workers, core::processor_count());
  EXPECT_EQ(pool_options(c).time_limit, 7.5);
  c.workers = 3;
  EXPECT_EQ(pool_options(c).workers, 3);
  EXPECT_THROW(ProcessPool(exact_fitness, {0, 1.0}), std::invalid_argument);
  EXPECT_THROW(ProcessPool(exact_fitness, {1, 0.0}), std::invalid_argument);
  EXPECT_TRUE(no_children_left());
}

TEST(ProcessPool, AnEvolutionIsIdenticalForOneTwoAndThreeWorkers) {
  const Config c = small_config(10, 4);
  const auto run = [&](Evaluator& e) {
    auto evo = Evolution::create(c, 42);
    evo->initialize(e);
    while (!evo->finished()) evo->step(e);
    return evo->checkpoint();
  };
  FunctionEvaluator in_process(analytic_fitness);
  const std::string expected = run(in_process);
  for (int workers : {1, 2, 3}) {
    ProcessPool pool(analytic_fitness, {workers, 10.0});
    EXPECT_EQ(run(pool), expected) << workers << " workers";
  }
}

// reference parts whose least and first failure tell the order they were folded in: one
// to three parts, part k goes 1 - k / 4 of the robot's fitness, and a robot whose root is
// powered fails in its parts 1 and 2, each naming itself
EvaluationParts graded_parts() {
  return {[](const robot::Robot& r) { return 1 + static_cast<int>(r.modules.size() % 3); },
          [](const robot::Robot& r, int k) {
            if (k > 0 && r.modules[0].kind == robot::Kind::powered) return Evaluation{0.0, "part " + std::to_string(k)};
            Evaluation e = analytic_fitness(r);
            e.fitness *= 1.0 - k / 4.0;
            return e;
          }};
}

TEST(ProcessPool, ReferencePartsAreJobsOfTheirOwnFoldedAsInOneProcessAndARunIsIdenticalForAnyWorkerCount) {
  const std::vector<robot::Robot> some = robots(12, 3);
  std::set<std::string> outcomes;
  for (int workers : {1, 2, 3}) {
    ProcessPool pool(analytic_fitness, {workers, 10.0}, graded_parts());
    const auto own = pool.evaluate(some);
    const auto reference = pool.evaluate_reference(some);
    for (std::size_t i = 0; i < some.size(); ++i) {
      EXPECT_EQ(own[i], analytic_fitness(some[i]));
      EXPECT_EQ(reference[i], evaluate_parts(graded_parts(), some[i])) << workers << " workers, robot " << i;
      outcomes.insert(reference[i].failure);
    }
  }
  // the robots make every case: no failure, and the first of two failures
  EXPECT_TRUE(outcomes.count("") == 1 && outcomes.count("part 1") == 1) << outcomes.size();
  EXPECT_EQ(outcomes.count("part 2"), 0u);
  // a pool without them fails such jobs, and says why
  ProcessPool bare(analytic_fitness, {1, 10.0});
  for (const auto& e : bare.evaluate_reference(some)) EXPECT_EQ(e, (Evaluation{0.0, "this pool has no reference conditions"}));

  Config c = small_config(10, 4);
  c.verify_top = 3;
  const auto run = [&](Evaluator& e) {
    auto evo = Evolution::create(c, 42);
    evo->initialize(e);
    while (!evo->finished()) evo->step(e);
    return evo->checkpoint();
  };
  FunctionEvaluator in_process(analytic_fitness, graded_parts());
  const std::string expected = run(in_process);
  for (int workers : {1, 3}) {
    ProcessPool p(analytic_fitness, {workers, 10.0}, graded_parts());
    EXPECT_EQ(run(p), expected) << workers << " workers";
  }
}

std::filesystem::path g_parts_file;  // where part_here writes which process ran it

// a part that takes a while and appends its process id to g_parts_file
Evaluation part_here(const robot::Robot& r, int) {
  ::usleep(200000);
  const std::string line = std::to_string(::getpid()) + "\n";
  const int fd = ::open(g_parts_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0 || ::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) ::_exit(9);
  ::close(fd);
  return analytic_fitness(r);
}

TEST(ProcessPool, TheReferencePartsOfOneRobotRunInSeveralWorkers) {
  adam::testing::TempDir tmp;
  g_parts_file = tmp / "parts";
  ProcessPool pool(analytic_fitness, {2, 10.0}, {[](const robot::Robot&) { return 4; }, part_here});
  const robot::Robot robot = robots(1, 11).front();
  EXPECT_EQ(pool.evaluate_reference({robot}).front(), analytic_fitness(robot));
  std::istringstream lines(adam::testing::read_file(g_parts_file));
  std::vector<int> ran;
  for (int pid = 0; lines >> pid;) ran.push_back(pid);
  EXPECT_EQ(ran.size(), 4u);
  const std::set<int> processes(ran.begin(), ran.end());
  EXPECT_EQ(processes.size(), 2u) << "the four parts of one robot ran in " << processes.size() << " of 2 workers";
}

TEST(ProcessPool, ARunWithCrashingRobotsGoesOn) {
  // robots whose root is a powered module with a large amplitude crash the worker
  const auto crashes = [](const robot::Robot& r) {
    return r.modules[0].kind == robot::Kind::powered && r.modules[0].amplitude > 45;
  };
  const auto fragile = [&](const robot::Robot& r) {
    if (crashes(r)) crash_now();
    return analytic_fitness(r);
  };
  // the same outcome, without crashing, in this process
  const auto expected_outcome = [&](const robot::Robot& r) {
    return crashes(r) ? Evaluation{0.0, "worker crashed (signal 11)"} : analytic_fitness(r);
  };
  const Config c = small_config(10, 4);
  ProcessPool pool(fragile, {2, 10.0});
  FunctionEvaluator emulated(expected_outcome);
  auto a = Evolution::create(c, 5);
  auto b = Evolution::create(c, 5);
  a->initialize(pool);
  b->initialize(emulated);
  int failed = 0;
  while (!a->finished()) {
    failed += a->step(pool).failed;
    b->step(emulated);
  }
  EXPECT_GT(failed, 0);
  EXPECT_EQ(pool.lost_workers(), failed + a->log()[0].failed);
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_EQ(a->checkpoint(), b->checkpoint());
#endif
}

TEST(JobCodec, JobsAndResultsReadBackExactlyAndMalformedOnesAreRefused) {
  const robot::Robot robot = robots(1, 5).front();
  const std::string job = encode_job(7, robot);
  const auto back = decode_job(job);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->index, 7u);
  EXPECT_TRUE(robot::identical(back->robot, robot));
  EXPECT_FALSE(decode_job(std::string_view(job).substr(0, job.size() - 1)).has_value());
  EXPECT_FALSE(decode_job(job + "x").has_value());
  EXPECT_EQ(back->part, -1);
  const std::string part = encode_job(7, robot, 5);
  const auto reference = decode_job(part);
  ASSERT_TRUE(reference.has_value());
  EXPECT_EQ(reference->part, 5);
  EXPECT_TRUE(robot::identical(reference->robot, robot));
  std::string bad = job;
  bad[4] = 2;  // the flag after the index is 0 or 1
  EXPECT_FALSE(decode_job(bad).has_value());
  bad = part;
  bad[8] = static_cast<char>(0x80);  // a part number beyond what an int holds
  EXPECT_FALSE(decode_job(bad).has_value());

  const Evaluation e{0.1 + 0.2, "worker crashed (signal 11)", 0.7 + 0.1, 0.4 + 0.2};
  const std::string result = encode_result(3, e);
  const auto read = decode_result(result);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->index, 3u);
  EXPECT_EQ(read->evaluation, e);  // the distances bit for bit
  EXPECT_FALSE(decode_result(std::string_view(result).substr(0, result.size() - 1)).has_value());
  EXPECT_FALSE(decode_result(result + "x").has_value());
  EXPECT_FALSE(decode_result("").has_value());
}

}  // namespace
}  // namespace adam::farm
