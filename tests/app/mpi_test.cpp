// `adam evolve` under mpirun: the same run with any number of ranks, and a rank that dies
// leaves a checkpoint that resumes without MPI.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include <chrono>
#include <thread>

#include "evo/evolution.h"
#include "support/mpirun.h"
#include "support/run_folder.h"

namespace adam::app {
namespace {

using namespace adam::testing;

const std::vector<std::string> kMpiEnv = mpi_env();

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override { write_file(tmp / "tiny.toml", kTinyConfig); }
  TempDir tmp;
};

TEST_F(Mpi, AnyNumberOfRanksGivesTheSameRunAsOneProcess) {
  ASSERT_EQ(run_adam({"evolve", tmp / "tiny.toml", "--out", tmp / "ref", "--quiet", "--no-report", "--workers", "1"}, tmp / "ref.log"),
            0);
  const auto reference = comparable_files(tmp / "ref");
  for (int ranks : {1, 2, 3}) {
    SCOPED_TRACE(ranks);
    const std::string dir = tmp / ("mpi" + std::to_string(ranks));
    ASSERT_EQ(run_mpirun(ranks, {"evolve", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "mpi.log"), 0)
        << read_file(tmp / "mpi.log");
    EXPECT_EQ(differences(comparable_files(dir), reference), "");
    const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
    if (ranks > 1) {
      EXPECT_EQ(j["workers"].get<int>(), ranks - 1);
    }
  }
}

TEST_F(Mpi, ASingleRankKeepsTheWorkerProcessesAndTheirCrashGuard) {
  // every robot of 3 modules crashes whatever evaluates it: a worker process, not rank 0
  const std::string dir = tmp / "single";
  auto env = kMpiEnv;
  env.push_back("ADAM_TEST_FAULT=crash:3");
  ASSERT_EQ(run_mpirun(1, {"evolve", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "single.log", env, ADAM_FAULTY_BINARY), 0)
      << read_file(tmp / "single.log");
  EXPECT_NE(read_file(dir + "/failures.csv").find("worker crashed (signal 11)"), std::string::npos);
}

TEST_F(Mpi, ADeadRankStopsTheRunWithItsCheckpointIntact) {
  // the 24th evaluation of a rank crashes it, whatever the robot: past the first iteration
  // even if one rank made them all (the baselines and the first population are 12, each
  // iteration 10), and before the end (72 over two ranks)
  const std::string dir = tmp / "dies";
  auto env = kMpiEnv;
  env.push_back("ADAM_TEST_FAULT=crash-after:24");
  const int code = run_mpirun(3, {"evolve", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "dies.log", env, ADAM_FAULTY_BINARY);
  EXPECT_NE(code, 0);
  const std::string log = read_file(tmp / "dies.log");
  EXPECT_NE(log.find("signal 11"), std::string::npos) << log;  // mpirun names the rank and the signal
  const auto saved = evo::Evolution::restore(read_file(dir + "/checkpoint.bin"));
  ASSERT_TRUE(saved.ok()) << core::format_all(saved.diagnostics());
  EXPECT_GE(saved->iteration(), 2);
  // resumed without MPI (and without the fault) it ends as a run that never failed
  ASSERT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, tmp / "resume.log"), 0) << read_file(tmp / "resume.log");
  ASSERT_EQ(run_adam({"evolve", tmp / "tiny.toml", "--out", tmp / "ref", "--quiet", "--no-report"}, tmp / "ref.log"), 0);
  EXPECT_EQ(differences(comparable_files(dir), comparable_files(tmp / "ref")), "");
}

TEST_F(Mpi, ARankThatHangsStopsTheRunInsteadOfWaitingForever) {
  // the limit is far above an evaluation, even sanitized on a busy machine: the hang is forever
  std::string cfg = kTinyConfig;
  cfg.replace(cfg.find("workers = 2"), 11, "workers = 2\nworker_time_limit = 4");
  write_file(tmp / "limited.toml", cfg);
  const std::string dir = tmp / "hangs";
  auto env = kMpiEnv;
  env.push_back("ADAM_TEST_FAULT=hang-after:24");  // after some checkpoints, as in the test above
  const int code = run_mpirun(3, {"evolve", tmp / "limited.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "hangs.log", env, ADAM_FAULTY_BINARY);
  EXPECT_NE(code, 0);
  const std::string log = read_file(tmp / "hangs.log");
  EXPECT_NE(log.find("took longer than worker_time_limit"), std::string::npos) << log;
  const auto saved = evo::Evolution::restore(read_file(dir + "/checkpoint.bin"));
  ASSERT_TRUE(saved.ok()) << core::format_all(saved.diagnostics());
  EXPECT_GE(saved->iteration(), 2) << log;
}

TEST_F(Mpi, SigtermFromTheLauncherSaysHowToResume) {
  // what Slurm sends: mpirun passes it on to the ranks, and may kill them soon after
  std::string cfg = kTinyConfig;
  cfg.replace(cfg.find("iterations = 6"), 14, "iterations = 100000");
  write_file(tmp / "long.toml", cfg);
  const std::string dir = tmp / "term";
  std::string line = "exec env";
  for (const auto& e : kMpiEnv) line += " " + e;
  line += " mpirun --oversubscribe -np 3 " + std::string(ADAM_BINARY) + " evolve " + (tmp / "long.toml") + " --out " +
          dir + " --quiet --no-report --workers 4 >" + (tmp / "term.log") + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 6000 && !std::filesystem::exists(dir + "/checkpoint.bin"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(dir + "/checkpoint.bin")) << read_file(tmp / "term.log");
  kill(pid, SIGTERM);
  EXPECT_NE(wait_adam(pid), 0);
  const std::string log = read_file(tmp / "term.log");
  EXPECT_NE(log.find("Resume with:\n  adam evolve --resume " + dir), std::string::npos) << log;
  EXPECT_NE(log.find("--workers has no effect under MPI with 3 ranks"), std::string::npos) << log;
  EXPECT_TRUE(evo::Evolution::restore(read_file(dir + "/checkpoint.bin")).ok());
}

}  // namespace
}  // namespace adam::app
