// Inputs a demanding user gives: outputs that would overwrite an input, interrupts in the
// middle of a movie, a run folder edited or copied into, two processes in one folder,
// endless files, bad sizes and names, unknown commands, standard input.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "support/cli_run.h"
#include "support/run_folder.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;
using adam::testing::run_cli;  // the in-process one, not app::run_cli

class Hardening : public ::testing::Test {
 protected:
  void SetUp() override {
    robot = tmp / "r.adam";
    fs::copy_file(source_path("examples/caterpillar.adam"), robot);
    write_file(tmp / "tiny.toml", kTinyConfig);
  }
  // every file of the folder, for "nothing else was written"
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(tmp.path())) out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  TempDir tmp;
  std::string robot;
};

// the processes (but zombies) whose command line holds `words`, its spaces as the NULs
// that separate arguments
std::vector<int> processes_running(std::string words) {
  std::replace(words.begin(), words.end(), ' ', '\0');
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline");
    const std::string line((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (line.find(words) != std::string::npos) out.push_back(std::stoi(name));
  }
  return out;
}

TEST_F(Hardening, NoCommandWritesOverItsOwnInput) {
  const std::string before = read_file(robot);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"simulate", robot, "--seconds", "0.2", "--trajectory", robot},
           {"render", robot, "--png", robot},
           {"export", robot, "--mjcf", robot},
           {"simulate", robot, "--seconds", "0.2", "--config", tmp / "tiny.toml", "--trajectory", tmp / "tiny.toml"}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.code, 1) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "the work was done before the check: " << r.out;
  }
  EXPECT_EQ(read_file(robot), before);
  // another existing file is replaced
  write_file(tmp / "old.csv", "old");
  EXPECT_EQ(run_cli({"simulate", robot, "--seconds", "0.2", "--trajectory", tmp / "old.csv"}).code, 0);
  EXPECT_EQ(read_file(tmp / "old.csv").rfind("# adam trajectory", 0), 0u);
}

TEST_F(Hardening, OutputsAreCheckedBeforeTheWorkStarts) {
  const auto expect_refused = [&](std::vector<std::string> args, const std::string& message, int code = 1) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "simulated before refusing: " << r.out;
  };
  expect_refused({"simulate", robot, "--video", tmp / "missing/m.mp4"}, "--video: no such folder");
  expect_refused({"simulate", robot, "--video", tmp / "m.avi"}, "--video must end in .mp4 or .webm");
  expect_refused({"simulate", robot, "--video", tmp / "m.mp4", "--size", "641x480"}, "a movie's sides must be even", 2);
  expect_refused({"simulate", robot, "--video", tmp / "m.mp4", "--size", "0x0"}, "each side must be in [16, 4096]", 2);
  expect_refused({"render", robot, "--png", tmp / "r.jpg"}, "--png must end in .png");
  expect_refused({"render", robot, "--png", tmp / "r.png", "--size", "8000x100"}, "each side must be in [16, 4096]", 2);
  expect_refused({"simulate", robot, "--trajectory", tmp.path()}, "is a folder, and a file is needed");
  EXPECT_FALSE(fs::exists(tmp / "r.jpg"));
}

TEST_F(Hardening, EmptyPathsAreErrorsNotDefaults) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"evolve", "--out", ""},
                                                                {"simulate", robot, "--video", ""},
                                                                {"render", robot, "--png", ""},
                                                                {"check", ""}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_NE(r.err.find("the path is empty"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists("out/default-1"));
}

TEST_F(Hardening, AnUnknownCommandIsNamedWithTheNearestOne) {
  auto r = run_cli({"chek", robot});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command 'chek'; did you mean 'check'?"), std::string::npos) << r.err;
  r = run_cli({"frobnicate"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  EXPECT_NE(run_cli({"--help"}).out.find("143 stopped by SIGTERM"), std::string::npos);
}

TEST_F(Hardening, StandardInputIsAFile) {
  const auto shell = [&](const std::string& line) {
    const int status = std::system(("cd '" + tmp.path() + "' && " + line + " > out.txt 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const std::string adam = ADAM_BINARY;
  EXPECT_EQ(shell(adam + " check - < r.adam"), 0) << read_file(tmp / "out.txt");
  EXPECT_NE(read_file(tmp / "out.txt").find("<stdin>: robot 'caterpillar'"), std::string::npos);
  EXPECT_EQ(shell(adam + " fmt - < r.adam"), 0);
  EXPECT_EQ(read_file(tmp / "out.txt").substr(0, 5), read_file(robot).substr(0, 5));
  EXPECT_EQ(shell("echo 'robot x body { module m0 powerd }' | " + adam + " check -"), 1);
  EXPECT_NE(read_file(tmp / "out.txt").find("<stdin>:1:"), std::string::npos) << read_file(tmp / "out.txt");
  EXPECT_EQ(shell(adam + " fmt -i - < r.adam"), 2);
}

TEST_F(Hardening, EndlessFilesAreRefusedAtTheirLimit) {
  const auto start = std::chrono::steady_clock::now();
  auto r = run_cli({"check", "/dev/zero"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/dev/zero: error: cannot read file: it is larger than the limit of 1 MiB"), std::string::npos)
      << r.err;
  r = run_cli({"simulate", robot, "--config", "/dev/zero"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("larger than the limit of 1 MiB"), std::string::npos) << r.err;
  // a limit, not a wait: both together read 2 MiB
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 60.0);
}

// starts `adam simulate` on a long movie and interrupts it once its movie is being written
void interrupt_a_movie(const std::string& dir, const std::string& robot, int signals, int signal_number) {
  const pid_t pid = start_adam({"simulate", robot, "--seconds", "120", "--video", dir + "/long.mp4", "--frames",
                                dir + "/frames"},
                               dir + "/log.txt");
  bool writing = false;
  for (int i = 0; i < 6000 && !writing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const auto& e : fs::directory_iterator(dir)) writing = writing || e.path().filename().string().find(".tmp") != std::string::npos;
  }
  ASSERT_TRUE(writing) << "the movie never started";
  for (int k = 0; k < signals; ++k) {
    kill(pid, signal_number);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(wait_adam(pid), 128 + signal_number) << read_file(dir + "/log.txt");
}

TEST_F(Hardening, AnInterruptedMovieLeavesNothingBehindAndSaysSo) {
  for (int signals : {1, 2}) {
    SCOPED_TRACE(signals);
    const std::string dir = tmp / ("movie" + std::to_string(signals));
    fs::create_directory(dir);
    interrupt_a_movie(dir, robot, signals, SIGINT);
    // no temp file, no movie; a second Ctrl-C, which stops at once, may leave the finished stills
    std::vector<std::string> left;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = fs::relative(e.path(), dir).string();
      if (signals == 2 && name.rfind("frames", 0) == 0 && name.find(".tmp") == std::string::npos) continue;
      left.push_back(name);
    }
    EXPECT_EQ(left, std::vector<std::string>{"log.txt"}) << "left behind: " << left.back();
    if (signals == 1) {
      EXPECT_NE(read_file(dir + "/log.txt").find("adam: interrupted; nothing more was written"), std::string::npos)
          << read_file(dir + "/log.txt");
    }
  }
  const std::string dir = tmp / "term";
  fs::create_directory(dir);
  interrupt_a_movie(dir, robot, 1, SIGTERM);
  EXPECT_NE(read_file(dir + "/log.txt").find("stopped by SIGTERM"), std::string::npos) << read_file(dir + "/log.txt");
}

// GStreamer reads its plugins anew into a registry file that does not exist yet, which
// takes a second or more: both Ctrl-Cs come while the encoder is being opened, and the
// movie's temp file, already made, must go too
TEST_F(Hardening, ASecondCtrlCWhileTheEncoderOpensLeavesNoTempFile) {
  const std::string dir = tmp / "opening";
  fs::create_directory(dir);
  const std::string registry = tmp / "fresh_gstreamer_registry.bin";
  ::setenv("GST_REGISTRY", registry.c_str(), 1);
  interrupt_a_movie(dir, robot, 2, SIGINT);
  ::unsetenv("GST_REGISTRY");
  std::vector<std::string> left;  // the stills' folder may stay, as after any second Ctrl-C
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (name.rfind("frames", 0) != 0 || name.find(".tmp") != std::string::npos) left.push_back(name);
  }
  EXPECT_EQ(left, std::vector<std::string>{"log.txt"}) << "left behind: " << left.back();
}

class RunFolders : public Hardening {
 protected:
  std::string finished_run(const std::string& name, const std::string& config) {
    const std::string dir = tmp / name;
    write_file(tmp / (name + ".toml"), config);
    EXPECT_EQ(run_adam({"evolve", tmp / (name + ".toml"), "--out", dir, "--quiet", "--no-report"}, dir + ".log"), 0)
        << read_file(dir + ".log");
    return dir;
  }
  std::string resume(const std::string& dir) {
    EXPECT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, dir + ".resume.log"), 1);
    return read_file(dir + ".resume.log");
  }
};

TEST_F(RunFolders, AResumeRefusesAConfigThatChangedAndNamesTheKeys) {
  std::string config = kTinyConfig;
  config.replace(config.find("iterations = 6"), 14, "iterations = 2");
  const std::string dir = finished_run("a", config);
  // every key that changes a result is bound to the checkpoint
  const std::string written = read_file(dir + "/config.toml");
  std::string edited = written;
  edited.replace(edited.find("seconds = 1.5"), 13, "seconds = 0.5");
  edited.replace(edited.find("population = 10"), 15, "population = 11");
  write_file(dir + "/config.toml", edited);
  const std::string log = resume(dir);
  EXPECT_NE(log.find("differs from the config"), std::string::npos) << log;
  EXPECT_NE(log.find("evolution.population 10 -> 11"), std::string::npos) << log;
  EXPECT_NE(log.find("simulation.seconds 1.5 -> 0.5"), std::string::npos) << log;
  // the number of workers changes no result: editing it is fine
  edited = written;
  edited.replace(edited.find("workers = 2"), 11, "workers = 1");
  write_file(dir + "/config.toml", edited);
  EXPECT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, dir + ".ok.log"), 0)
      << read_file(dir + ".ok.log");
}

TEST_F(RunFolders, AnotherRunsCheckpointIsRefused) {
  std::string one = kTinyConfig, two = kTinyConfig;
  one.replace(one.find("iterations = 6"), 14, "iterations = 2");
  two.replace(two.find("iterations = 6"), 14, "iterations = 2");
  two.replace(two.find("seed = 11"), 9, "seed = 9");
  const std::string a = finished_run("a", one);
  const std::string b = finished_run("b", two);
  fs::copy_file(b + "/checkpoint.bin", a + "/checkpoint.bin", fs::copy_options::overwrite_existing);
  const std::string log = resume(a);
  EXPECT_NE(log.find("seed 9 -> 11"), std::string::npos) << log;
  // the report refuses it too
  const auto r = run_cli({"report", a});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("differs from the config"), std::string::npos) << r.err;
}

TEST_F(RunFolders, OneProcessAtATimeInARunFolder) {
  std::string config = kTinyConfig;
  config.replace(config.find("iterations = 6"), 14, "iterations = 400");
  write_file(tmp / "long.toml", config);
  const std::string dir = tmp / "busy";
  const pid_t first = start_adam({"evolve", tmp / "long.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "first.log");
  for (int i = 0; i < 3000 && !fs::exists(dir + "/checkpoint.bin"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(dir + "/checkpoint.bin")) << read_file(tmp / "first.log");
  EXPECT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, tmp / "second.log"), 1);
  EXPECT_NE(read_file(tmp / "second.log").find("is in use by another adam process (pid " + std::to_string(first) + ")"),
            std::string::npos)
      << read_file(tmp / "second.log");
  const auto report = run_cli({"report", dir});
  EXPECT_EQ(report.code, 1);
  EXPECT_NE(report.err.find("is in use by another adam process"), std::string::npos) << report.err;
  kill(first, SIGKILL);
  wait_adam(first);
  // the kernel released the dead process's lock
  const auto after = run_cli({"report", dir, "--dossiers", "1"});
  EXPECT_EQ(after.code, 0) << after.err;
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
}

TEST_F(RunFolders, AnInterruptedReportLeavesNoHalfReport) {
  std::string config = kTinyConfig;
  config.replace(config.find("seconds = 1.5"), 13, "seconds = 60");  // a long movie to interrupt
  config.replace(config.find("iterations = 6"), 14, "iterations = 0");
  const std::string dir = finished_run("a", config);
  const pid_t pid = start_adam({"report", dir}, tmp / "report.log");
  // the report's first step: the dossiers, whose workers are killed when it is interrupted
  for (int i = 0; i < 6000 && !fs::exists(dir + "/.report-partial/dossiers"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_adam(pid), 130) << read_file(tmp / "report.log");
  EXPECT_NE(read_file(tmp / "report.log").find("interrupted"), std::string::npos) << read_file(tmp / "report.log");
  EXPECT_FALSE(fs::exists(dir + "/.report-partial"));
  EXPECT_FALSE(fs::exists(dir + "/report"));
  // and no worker outlives it
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!processes_running("report " + dir).empty() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(processes_running("report " + dir), std::vector<int>{});
}

TEST_F(RunFolders, AFolderWithOtherFilesIsNotCalledARun) {
  fs::create_directory(tmp / "mine");
  write_file(tmp / "mine/notes.txt", "mine");
  const auto r = run_cli({"evolve", tmp / "tiny.toml", "--out", tmp / "mine", "--quiet", "--no-report"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is not empty and holds no run"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(tmp / "mine/notes.txt"), "mine");
}

}  // namespace
}  // namespace adam::app
