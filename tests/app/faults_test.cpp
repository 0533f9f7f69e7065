// Faults a long run must survive: the physics blowing up, kills at any moment, a full
// disk and a folder that turns read-only. (Crashing and hanging workers, interrupts and
// corrupt checkpoints are in evolve_test.cpp, dead MPI ranks in mpi_test.cpp.)

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <random>
#include <thread>

#include "evo/evolution.h"
#include "support/run_folder.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;

class Faults : public ::testing::Test {
 protected:
  void SetUp() override { write_file(tmp / "tiny.toml", kTinyConfig); }
  std::string reference_run() {
    const std::string dir = tmp / "ref";
    if (!fs::exists(dir)) {
      EXPECT_EQ(run_adam({"evolve", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "ref.log"), 0);
    }
    return dir;
  }
  // a shell script run in its own user and mount namespace, where it may mount a tmpfs
  int in_namespace(const std::string& script) {
    write_file(tmp / "script.sh", "set -u\n" + script);
    const int status = std::system(("unshare -rm sh " + (tmp / "script.sh") + " >" + (tmp / "script.log") + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  TempDir tmp;
};

TEST_F(Faults, PhysicsThatBlowsUpScoresZeroWithItsReason) {
  // gains far too high for the step: most robots' simulations blow up
  std::string cfg = kTinyConfig;
  cfg += "motor_stiffness = 100\nmotor_damping = 0.001\ntorque_limit = 100\nspeed_limit = 1000\ndt = 0.02\n";
  write_file(tmp / "wild.toml", cfg);
  ASSERT_EQ(run_adam({"evolve", tmp / "wild.toml", "--out", tmp / "wild", "--quiet", "--no-report"}, tmp / "wild.log"), 0)
      << read_file(tmp / "wild.log");
  const std::string failures = read_file(tmp / "wild/failures.csv");
  // the servo's torque is bounded, so the hinges fly past their stops before a body is fast
  EXPECT_NE(failures.find("degrees, past its 90 degree stop at t = "), std::string::npos) << failures;
  const auto j = nlohmann::json::parse(read_file(tmp / "wild/run.json"));
  EXPECT_TRUE(j["finished"].get<bool>());
  EXPECT_GT(j["failed_evaluations"].get<int>(), 10);
}

TEST_F(Faults, KilledAtTwentyMomentsAndResumedEveryTimeEndsTheSame) {
  const auto started_at = std::chrono::steady_clock::now();
  const auto reference = comparable_files(reference_run());
  double length = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
  // one random moment in each twentieth of the run's length: starting up, the baselines,
  // every iteration, the end. Every kill must land while the run is going: when a run
  // ends first (the machine got less busy than when the reference was timed), the
  // length is shortened and the trial tried again.
  std::mt19937 random(20);
  std::uniform_real_distribution<double> within(0.0, 1.0);
  int retries = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const std::string dir = tmp / ("kill" + std::to_string(trial));
    const double fraction = (trial + within(random)) / 20.0;
    for (;;) {
      const pid_t pid = start_adam({"evolve", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "kill.log");
      std::this_thread::sleep_for(std::chrono::duration<double>(length * fraction));
      kill(pid, SIGKILL);
      const int code = wait_adam(pid);
      if (code == 128 + SIGKILL) break;
      ASSERT_EQ(code, 0) << read_file(tmp / "kill.log");
      ASSERT_LT(++retries, 40) << "the runs keep ending before their kills";
      length *= 0.8;
      fs::remove_all(dir);
    }
    // resume what was saved; a kill before the config was written left no run at all
    const bool started = fs::exists(dir + "/config.toml");
    const std::vector<std::string> again = started ? std::vector<std::string>{"evolve", "--resume", dir, "--quiet", "--no-report"}
                                                   : std::vector<std::string>{"evolve", tmp / "tiny.toml", "--out", dir,
                                                                              "--quiet", "--no-report"};
    ASSERT_EQ(run_adam(again, tmp / "again.log"), 0) << read_file(tmp / "again.log");
    EXPECT_EQ(differences(comparable_files(dir), reference), "");
  }
}

TEST_F(Faults, AFullDiskStopsTheRunWithItsLastCheckpointIntact) {
  // 40 KiB hold the first iterations of the tiny run, not all of them
  const std::string disk = tmp / "disk";
  fs::create_directory(disk);
  const int code = in_namespace("mount -t tmpfs -o size=40k tmpfs " + disk + "\n" + ADAM_BINARY + " evolve " +
                                (tmp / "tiny.toml") + " --out " + disk + "/run --quiet --no-report\ncode=$?\n" + "cp -r " + disk +
                                "/run " + (tmp / "saved") + "\nexit $code\n");
  const std::string log = read_file(tmp / "script.log");
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("No space left on device"), std::string::npos) << log;
  EXPECT_NE(log.find("checkpoint in " + disk + "/run is intact"), std::string::npos) << log;
  // what was saved is a sound checkpoint, and resuming it (elsewhere) ends as the reference
  const auto saved = evo::Evolution::restore(read_file(tmp / "saved/checkpoint.bin"));
  ASSERT_TRUE(saved.ok()) << core::format_all(saved.diagnostics());
  EXPECT_LT(saved->iteration(), 6);
  ASSERT_EQ(run_adam({"evolve", "--resume", tmp / "saved", "--quiet", "--no-report"}, tmp / "resume.log"), 0)
      << read_file(tmp / "resume.log");
  EXPECT_EQ(differences(comparable_files(tmp / "saved"), comparable_files(reference_run())), "");
}

TEST_F(Faults, AFolderThatTurnsReadOnlyStopsTheRunCleanly) {
  std::string cfg = kTinyConfig;
  cfg.replace(cfg.find("iterations = 6"), 14, "iterations = 40");
  write_file(tmp / "long.toml", cfg);
  const std::string disk = tmp / "disk";
  fs::create_directory(disk);
  const std::string adam = ADAM_BINARY;
  const int code = in_namespace("mount -t tmpfs tmpfs " + disk + "\n" + adam + " evolve " + (tmp / "long.toml") +
                                " --out " + disk + "/run --quiet --no-report &\npid=$!\n" +
                                "while [ $(cat " + disk + "/run/log.csv 2>/dev/null | wc -l) -lt 4 ]; do sleep 0.01; done\n" +
                                "mount -o remount,ro " + disk + "\nwait $pid\ncode=$?\ncp -r " + disk + "/run " +
                                (tmp / "saved") + "\nexit $code\n");
  const std::string log = read_file(tmp / "script.log");
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("Read-only file system"), std::string::npos) << log;
  const auto saved = evo::Evolution::restore(read_file(tmp / "saved/checkpoint.bin"));
  ASSERT_TRUE(saved.ok()) << core::format_all(saved.diagnostics());
  EXPECT_GE(saved->iteration(), 2);
}

}  // namespace
}  // namespace adam::app
