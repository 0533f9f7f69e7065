// The pool beneath the evolution's ProcessPool, as the report's dossiers use it: jobs and
// replies as bytes, state that stays in the worker, and a run that can be stopped.

#include "farm/worker_pool.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/machine.h"

namespace adam::farm {
namespace {

using Clock = std::chrono::steady_clock;

TEST(WorkerPool, EveryJobGetsItsOwnReplyInOrder) {
  WorkerPool pool([](std::string_view job) { return "done " + std::string(job); }, {2, 10.0});
  std::vector<std::string> jobs;
  for (int i = 0; i < 7; ++i) jobs.push_back(std::string(static_cast<std::size_t>(i), 'x') + std::to_string(i));
  jobs.push_back("");  // an empty job and an empty reply are bytes like any others
  const auto replies = pool.run(jobs);
  ASSERT_EQ(replies.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(replies[i].failure, "");
    EXPECT_EQ(replies[i].bytes, "done " + jobs[i]);
  }
}

TEST(WorkerPool, WhatAWorkerChangesStaysInTheWorker) {
  WorkerPool pool(
      [](std::string_view) {
        ::setenv("ADAM_WORKER_POOL_TEST", "set in a worker", 1);
        return std::to_string(::getpid());
      },
      {1, 10.0});
  const auto replies = pool.run({"a"});
  ASSERT_EQ(replies.at(0).failure, "");
  EXPECT_NE(replies[0].bytes, std::to_string(::getpid()));
  EXPECT_EQ(std::getenv("ADAM_WORKER_POOL_TEST"), nullptr);
}

TEST(WorkerPool, AnInterruptOrATerminationSentToTheWorkersIsTheCallersToHandle) {
  // a Ctrl-C on the terminal, or a batch system's SIGTERM to the whole process group,
  // reaches the workers in the middle of a job: the job still ends with its reply
  WorkerPool pool(
      [](std::string_view job) {
        std::raise(job == "int" ? SIGINT : SIGTERM);
        return "done " + std::string(job);
      },
      {2, 10.0});
  const auto replies = pool.run({"int", "term", "term"});
  for (const auto& r : replies) EXPECT_EQ(r.failure, "");
  EXPECT_EQ(replies.at(1).bytes, "done term");
  EXPECT_EQ(pool.lost_workers(), 0);
}

TEST(WorkerPool, AStopEndsTheRunAtOnceAndFailsWhatIsNotDone) {
  WorkerPool pool(
      [](std::string_view job) {
        if (job == "slow") ::sleep(60);
        return std::string(job);
      },
      {2, 100.0});
  const auto start = Clock::now();
  std::atomic<int> asked{0};
  const auto replies = pool.run({"slow", "slow", "slow", "slow"}, [&] { return ++asked > 3; });
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_LT(took, 10.0) << "the workers were waited for instead of stopped";
  ASSERT_EQ(replies.size(), 4u);
  for (const auto& r : replies) EXPECT_EQ(r.failure, "interrupted");
  EXPECT_EQ(pool.lost_workers(), 2);
  // the pool serves again, with new workers
  const auto again = pool.run({"fast"});
  EXPECT_EQ(again.at(0).bytes, "fast");
}

TEST(WorkerPool, ARunNeverStoppedIsTheRunWithoutAStop) {
  WorkerPool pool([](std::string_view job) { return std::string(job) + "!"; }, {2, 10.0});
  const auto replies = pool.run({"a", "b", "c"}, [] { return false; });
  for (std::size_t i = 0; i < replies.size(); ++i) EXPECT_EQ(replies[i].bytes, std::string(1, "abc"[i]) + "!");
}

TEST(WorkerPool, AnExceptionEndsTheWorkerAndNotTheCaller) {
  WorkerPool pool(
      [](std::string_view job) -> std::string {
        if (job == "throw") throw std::runtime_error("bad job");
        return std::string(job);
      },
      {1, 10.0});
  const auto replies = pool.run({"a", "throw", "b"});
  EXPECT_EQ(replies[0].bytes, "a");
  EXPECT_EQ(replies[1].failure, "worker crashed (exit status 4)");
  EXPECT_EQ(replies[2].bytes, "b");
  EXPECT_EQ(pool.lost_workers(), 1);
}

// the report's dossiers run the pool from a thread beside others, where it must not fork
TEST(WorkerPool, WithoutReplacementTheWorkersLeftTakeTheJobsAndNoneIsForked) {
  const auto serve = [](std::string_view job) -> std::string {
    if (job == "throw") throw std::runtime_error("bad job");
    return std::string(job);
  };
  PoolOptions options{2, 10.0};
  options.replace_lost = false;
  WorkerPool two(serve, options);
  const std::vector<int> pids = two.worker_pids();
  std::vector<Reply> replies;
  std::thread beside([&] { replies = two.run({"a", "throw", "b", "c", "d"}); });
  beside.join();
  EXPECT_EQ(replies.at(1).failure, "worker crashed (exit status 4)");
  for (const std::size_t k : {0u, 2u, 3u, 4u}) EXPECT_EQ(replies.at(k).bytes, std::string(1, "a?bcd"[k]));
  ASSERT_EQ(two.worker_pids().size(), 1u);
  EXPECT_TRUE(two.worker_pids()[0] == pids[0] || two.worker_pids()[0] == pids[1]) << "a worker was forked";

  options.workers = 1;
  WorkerPool one(serve, options);
  replies = one.run({"a", "throw", "b"});
  EXPECT_EQ(replies.at(0).bytes, "a");
  EXPECT_EQ(replies.at(1).failure, "worker crashed (exit status 4)");
  EXPECT_EQ(replies.at(2).failure, "no worker left (the others were lost)");
  EXPECT_TRUE(one.worker_pids().empty());

  // a worker killed while idle leaves its jobs to the other
  options.workers = 2;
  WorkerPool idle(serve, options);
  ::kill(idle.worker_pids().at(0), SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  replies = idle.run({"a", "b", "c"});
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(replies.at(k).bytes, std::string(1, "abc"[k])) << replies[k].failure;
  EXPECT_EQ(idle.worker_pids().size(), 1u);
  EXPECT_EQ(idle.lost_workers(), 1);
}

// the precondition of a safe fork, as the report checks it before starting workers
TEST(WorkerPool, ThreadCountSeesEveryThreadOfThisProcess) {
  EXPECT_EQ(core::thread_count(), 1);
  std::atomic<bool> done{false};
  std::thread other([&] {
    while (!done) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  EXPECT_EQ(core::thread_count(), 2);
  done = true;
  other.join();
  // a joined thread may linger in /proc for a moment while the kernel reaps it
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (core::thread_count() != 1 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(core::thread_count(), 1);
}

}  // namespace
}  // namespace adam::farm
